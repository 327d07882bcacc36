// numpy arrays to core images and back, for the modules of the package.
#include "python/src/bindings.h"

#include <cstring>

namespace shadelab::python {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

Image image_from_array(const py::handle& array, const char* function) {
    const FloatArray a = FloatArray::ensure(array);
    if (!a || a.ndim() != 3 || a.shape(2) != 3 || a.shape(0) < 1 || a.shape(1) < 1) {
        std::string shape = "not an array of numbers";
        if (a) {
            shape = "shape (";
            for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
            shape += a.ndim() == 1 ? ",)" : ")";
        }
        throw py::value_error(std::string(function) + ": expected an image of shape (height, width, 3), got " + shape);
    }
    Image image(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
    std::memcpy(image.pixels.data(), a.data(), image.pixels.size() * sizeof(glm::vec3));
    return image;
}

py::array_t<std::uint8_t> bytes_to_array(std::vector<std::uint8_t> bytes, int width, int height) {
    auto* owned = new std::vector<std::uint8_t>(std::move(bytes));
    py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
    return py::array_t<std::uint8_t>({py::ssize_t(height), py::ssize_t(width), py::ssize_t(3)},
                                     {py::ssize_t(width) * 3, py::ssize_t(3), py::ssize_t(1)}, owned->data(), owner);
}

}  // namespace shadelab::python
