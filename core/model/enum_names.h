// The names the preset format, the command line and the UI use for enumerations.
#pragma once

#include "core/model/model.h"

#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace shadelab {

template <class E>
struct EnumNames;

template <>
struct EnumNames<Shading> {
    static constexpr std::array<std::pair<Shading, std::string_view>, 3> table{
        {{Shading::flat, "flat"}, {Shading::gouraud, "gouraud"}, {Shading::phong, "phong"}}};
};
template <>
struct EnumNames<SpecularModel> {
    static constexpr std::array<std::pair<SpecularModel, std::string_view>, 2> table{
        {{SpecularModel::phong, "phong"}, {SpecularModel::blinn_phong, "blinn-phong"}}};
};
template <>
struct EnumNames<Viewer> {
    static constexpr std::array<std::pair<Viewer, std::string_view>, 2> table{
        {{Viewer::local, "local"}, {Viewer::infinite, "infinite"}}};
};
template <>
struct EnumNames<Overflow> {
    static constexpr std::array<std::pair<Overflow, std::string_view>, 2> table{
        {{Overflow::clamp, "clamp"}, {Overflow::normalize, "normalize"}}};
};
template <>
struct EnumNames<ColorSpace> {
    static constexpr std::array<std::pair<ColorSpace, std::string_view>, 2> table{
        {{ColorSpace::classic, "classic"}, {ColorSpace::linear, "linear"}}};
};
template <>
struct EnumNames<LightType> {
    static constexpr std::array<std::pair<LightType, std::string_view>, 3> table{
        {{LightType::point, "point"}, {LightType::directional, "directional"}, {LightType::spot, "spot"}}};
};
template <>
struct EnumNames<MeshShape> {
    static constexpr std::array<std::pair<MeshShape, std::string_view>, 8> table{
        {{MeshShape::sphere, "sphere"}, {MeshShape::cube, "cube"}, {MeshShape::torus, "torus"},
         {MeshShape::plane, "plane"}, {MeshShape::t_junction, "t-junction"}, {MeshShape::corrugated, "corrugated"},
         {MeshShape::quad_pair, "quad-pair"}, {MeshShape::file, "file"}}};
};

template <class E>
constexpr std::string_view enum_name(E value) {
    for (const auto& [v, name] : EnumNames<E>::table)
        if (v == value) return name;
    return "?";
}

template <class E>
constexpr std::optional<E> parse_enum(std::string_view name) {
    for (const auto& [v, n] : EnumNames<E>::table)
        if (n == name) return v;
    return std::nullopt;
}

}  // namespace shadelab
