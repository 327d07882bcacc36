#include "bench/llvmpipe.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "core/model/camera.h"

#include <glm/gtc/type_ptr.hpp>

#include <stdexcept>
#include <vector>

namespace shadelab::bench {

namespace {

constexpr int kMaxLights = 16;

// The equation of docs/model.md, as core/shading/illumination.cpp evaluates it (local viewer, Phong specular).
constexpr const char* kIlluminate = R"(
uniform vec3 ambient;            // La ka
uniform vec3 eye;
uniform float shininess;
uniform int light_count;
uniform vec4 light_position[16]; // w = 0: a directional light, xyz = L
uniform vec3 light_diffuse[16];  // Ld kd
uniform vec3 light_specular[16]; // Ls ks
uniform vec3 light_attenuation[16];
vec3 illuminate(vec3 p, vec3 n) {
    vec3 v = normalize(eye - p);
    vec3 sum = ambient;
    for (int k = 0; k < light_count; ++k) {
        vec3 l = light_position[k].xyz;
        float f_att = 1.0;
        if (light_position[k].w != 0.0) {
            vec3 to_light = l - p;
            float d = length(to_light);
            l = to_light / d;
            vec3 c = light_attenuation[k];
            f_att = min(1.0 / (c.x + c.y * d + c.z * d * d), 1.0);
        }
        float n_dot_l = dot(n, l);
        if (n_dot_l > 0.0) {
            vec3 r = 2.0 * n_dot_l * n - l;
            float spec = pow(max(dot(r, v), 0.0), shininess);
            sum += f_att * (light_diffuse[k] * n_dot_l + light_specular[k] * spec);
        }
    }
    return sum;
}
)";

constexpr const char* kPhongVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 world_to_clip;
out vec3 world_position;
out vec3 world_normal;
void main() {
    world_position = position;
    world_normal = normal;
    gl_Position = world_to_clip * vec4(position, 1.0);
}
)";
constexpr const char* kPhongFragment = R"(
in vec3 world_position;
in vec3 world_normal;
out vec4 color;
void main() { color = vec4(illuminate(world_position, normalize(world_normal)), 1.0); }
)";
constexpr const char* kGouraudVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 world_to_clip;
out vec3 radiance;
void main() {
    radiance = illuminate(position, normal);
    gl_Position = world_to_clip * vec4(position, 1.0);
}
)";
constexpr const char* kGouraudFragment = R"(
in vec3 radiance;
out vec4 color;
void main() { color = vec4(radiance, 1.0); }
)";

GLuint compile(GLenum type, const std::string& source) {
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("llvmpipe: shader: ") + log);
    }
    return shader;
}

GLuint link(const char* vertex, const char* fragment, bool lighting_in_vertex) {
    const std::string header = "#version 330 core\n";
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, header + (lighting_in_vertex ? kIlluminate : "") + vertex));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, header + (lighting_in_vertex ? "" : kIlluminate) + fragment));
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("llvmpipe: program does not link");
    return program;
}

}  // namespace

struct Llvmpipe::State {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;
    int width = 0, height = 0;
    GLuint phong = 0, gouraud = 0, vao = 0, vbo[3] = {0, 0, 0};
    const Mesh* uploaded = nullptr;
};

Llvmpipe::Llvmpipe() : state_(std::make_unique<State>()) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    state_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!state_->context) throw std::runtime_error("llvmpipe: OSMesaCreateContextAttribs failed");
    state_->width = state_->height = 16;
    state_->buffer.resize(16 * 16 * 4);
    if (!OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
        throw std::runtime_error("llvmpipe: OSMesaMakeCurrent failed");
    state_->phong = link(kPhongVertex, kPhongFragment, false);
    state_->gouraud = link(kGouraudVertex, kGouraudFragment, true);
    glGenVertexArrays(1, &state_->vao);
    glBindVertexArray(state_->vao);
    glGenBuffers(3, state_->vbo);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // counter-clockwise front faces, as ours
}

Llvmpipe::~Llvmpipe() {
    if (state_->context) OSMesaDestroyContext(state_->context);
}

std::string Llvmpipe::renderer_name() const {
    return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

bool Llvmpipe::supports(const Frame& frame) {
    const RenderSettings& r = frame.scene.render;
    return r.shading != Shading::flat && r.specular_model == SpecularModel::phong && r.viewer == Viewer::local &&
           frame.scene.lights.size() <= kMaxLights;
}

void Llvmpipe::draw(const Frame& frame) {
    State& s = *state_;
    const RenderSettings& r = frame.scene.render;
    if (r.width != s.width || r.height != s.height) {
        s.width = r.width;
        s.height = r.height;
        s.buffer.assign(std::size_t(s.width) * s.height * 4, 0);
        OSMesaMakeCurrent(s.context, s.buffer.data(), GL_UNSIGNED_BYTE, s.width, s.height);
        glViewport(0, 0, s.width, s.height);
    }
    const Mesh& mesh = *frame.mesh;
    if (s.uploaded != &mesh) {
        glBindBuffer(GL_ARRAY_BUFFER, s.vbo[0]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * sizeof(glm::vec3)), mesh.positions.data(), GL_STATIC_DRAW);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, s.vbo[1]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.normals.size() * sizeof(glm::vec3)), mesh.normals.data(), GL_STATIC_DRAW);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.vbo[2]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                     GL_STATIC_DRAW);
        s.uploaded = &mesh;
    }
    const GLuint program = r.shading == Shading::gouraud ? s.gouraud : s.phong;
    glUseProgram(program);

    // Our clip space (x, y, w), plus a z row mapping w in [0.01, 1000] to depth [-1, 1].
    glm::mat4 m = make_projection(frame.scene.camera, r.width, r.height).world_to_clip;
    const float n = 0.01f, f = 1000.0f, a = (f + n) / (f - n), b = -2.0f * f * n / (f - n);
    for (int c = 0; c < 4; ++c) m[c][2] = a * m[c][3] + (c == 3 ? b : 0.0f);
    const auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    glUniformMatrix4fv(at("world_to_clip"), 1, GL_FALSE, glm::value_ptr(m));
    const Material& mat = frame.material;
    const Scene& scene = frame.scene;
    glUniform3f(at("ambient"), float(scene.ambient.r * mat.ka.r), float(scene.ambient.g * mat.ka.g),
                float(scene.ambient.b * mat.ka.b));
    glUniform3f(at("eye"), float(scene.camera.eye.x), float(scene.camera.eye.y), float(scene.camera.eye.z));
    glUniform1f(at("shininess"), float(mat.shininess));
    std::vector<float> position, diffuse, specular, attenuation;
    for (const Light& light : scene.lights) {
        if (!light.enabled) continue;
        const Vec3 p = light.type == LightType::point ? light.position : -glm::normalize(light.direction);
        position.insert(position.end(), {float(p.x), float(p.y), float(p.z), light.type == LightType::point ? 1.0f : 0.0f});
        const Color d = light.intensity * light.diffuse * mat.kd, sp = light.intensity * light.specular * mat.ks;
        diffuse.insert(diffuse.end(), {float(d.r), float(d.g), float(d.b)});
        specular.insert(specular.end(), {float(sp.r), float(sp.g), float(sp.b)});
        const Attenuation& c = light.attenuation;
        attenuation.insert(attenuation.end(), {float(c.c1), float(c.c2), float(c.c3)});
    }
    const GLsizei count = GLsizei(position.size() / 4);
    glUniform1i(at("light_count"), count);
    if (count > 0) {
        glUniform4fv(at("light_position"), count, position.data());
        glUniform3fv(at("light_diffuse"), count, diffuse.data());
        glUniform3fv(at("light_specular"), count, specular.data());
        glUniform3fv(at("light_attenuation"), count, attenuation.data());
    }
    glClearColor(float(r.background.r), float(r.background.g), float(r.background.b), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
}

}  // namespace shadelab::bench
