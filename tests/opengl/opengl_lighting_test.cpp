// Shadelab's OpenGL terms (docs/model.md, "OpenGL's lighting model") against real OpenGL:
// Mesa's OSMesa, the fixed-function pipeline (glLight, glMaterial) for Gouraud shading
// with the Blinn-Phong specular and a local viewer, and a GLSL shader of the same
// equations for per-pixel Phong shading. Both images are 8-bit; the pixels both cover
// must agree within 1/255 at the 99th percentile.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "core/model/camera.h"
#include "core/model/mesh.h"
#include "core/render/renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace shadelab {
namespace {

constexpr int kSide = 256;

struct Frame {
    std::vector<unsigned char> rgb;  // top row first
    std::vector<bool> covered;
};

// A compatibility-profile context: fixed function and GLSL 1.30 both.
class Context {
public:
    Context() {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        buffer_.resize(std::size_t(kSide) * kSide * 4);
        ok_ = context_ && OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide);
    }
    ~Context() {
        if (!context_) return;
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }
    bool ok() const { return ok_; }
    // The buffer, rows flipped to top first; covered where alpha is set (cleared to 0).
    Frame read() const {
        glFinish();
        Frame f;
        f.rgb.resize(std::size_t(kSide) * kSide * 3);
        f.covered.resize(std::size_t(kSide) * kSide);
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                const unsigned char* p = &buffer_[(std::size_t(kSide - 1 - y) * kSide + x) * 4];
                const std::size_t k = std::size_t(y) * kSide + x;
                for (int c = 0; c < 3; ++c) f.rgb[3 * k + c] = p[c];
                f.covered[k] = p[3] != 0;
            }
        return f;
    }

private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_;
    bool ok_ = false;
};

// The world-to-eye matrix of the camera (any rigid one: lighting is invariant under
// it), and the projection that makes GL's clip space ours, with a depth row.
void load_camera(const Camera& camera) {
    const glm::mat4 view = glm::lookAt(glm::vec3(camera.eye), glm::vec3(camera.target), glm::vec3(camera.up));
    glm::mat4 m = make_projection(camera, kSide, kSide).world_to_clip;
    const float n = 0.01f, f = 1000.0f, a = (f + n) / (f - n), b = -2.0f * f * n / (f - n);
    for (int c = 0; c < 4; ++c) m[c][2] = a * m[c][3] + (c == 3 ? b : 0.0f);
    const glm::mat4 projection = m * glm::inverse(view);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(view));
}

void set4(GLenum face_or_light, GLenum name, const glm::dvec3& v, float w, bool light) {
    const float value[4] = {float(v.x), float(v.y), float(v.z), w};
    if (light) glLightfv(face_or_light, name, value);
    else glMaterialfv(face_or_light, name, value);
}

void draw_mesh(const Mesh& mesh) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

void clear() {
    glViewport(0, 0, kSide, kSide);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

// The scene with OpenGL's fixed function: glLight, glMaterial, glLightModel.
Frame render_fixed_function(const Context& gl, const Material& mat, const Scene& scene, const Mesh& mesh) {
    clear();
    glUseProgram(0);
    load_camera(scene.camera);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    const bool two_sided = scene.render.two_sided;
    if (two_sided) glDisable(GL_CULL_FACE);
    else glEnable(GL_CULL_FACE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_sided ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    const float global[4] = {float(scene.ambient.r), float(scene.ambient.g), float(scene.ambient.b), 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global);
    set4(GL_FRONT_AND_BACK, GL_AMBIENT, mat.ka, 1, false);
    set4(GL_FRONT_AND_BACK, GL_DIFFUSE, mat.kd, 1, false);
    set4(GL_FRONT_AND_BACK, GL_SPECULAR, mat.ks, 1, false);
    set4(GL_FRONT_AND_BACK, GL_EMISSION, mat.emission, 1, false);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, float(mat.shininess));
    for (int i = 0; i < 8; ++i) glDisable(GL_LIGHT0 + i);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const GLenum id = GL_LIGHT0 + GLenum(i);
        glEnable(id);
        set4(id, GL_AMBIENT, l.intensity * l.ambient, 1, true);
        set4(id, GL_DIFFUSE, l.intensity * l.diffuse, 1, true);
        set4(id, GL_SPECULAR, l.intensity * l.specular, 1, true);
        if (l.type == LightType::directional) set4(id, GL_POSITION, -l.direction, 0, true);
        else set4(id, GL_POSITION, l.position, 1, true);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.type == LightType::directional ? 1.0f : float(l.attenuation.c1));
        glLightf(id, GL_LINEAR_ATTENUATION, l.type == LightType::directional ? 0.0f : float(l.attenuation.c2));
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.type == LightType::directional ? 0.0f : float(l.attenuation.c3));
        const bool spot = l.type == LightType::spot;
        set4(id, GL_SPOT_DIRECTION, l.spot_direction, 0, true);
        glLightf(id, GL_SPOT_CUTOFF, spot ? float(l.spot_cutoff) : 180.0f);
        glLightf(id, GL_SPOT_EXPONENT, spot ? float(l.spot_exponent) : 0.0f);
    }
    draw_mesh(mesh);
    glDisable(GL_LIGHTING);
    return gl.read();
}

// The equation of docs/model.md with OpenGL's terms, per pixel: emission, per-light
// ambient, spot lights, the capped f_att, Phong's R.V and a local viewer.
constexpr const char* kVertex = R"(#version 130
in vec3 position;
in vec3 normal;
uniform mat4 world_to_clip;
out vec3 world_position;
out vec3 world_normal;
void main() {
    world_position = position;
    world_normal = normal;
    gl_Position = world_to_clip * vec4(position, 1.0);
}
)";
constexpr const char* kFragment = R"(#version 130
in vec3 world_position;
in vec3 world_normal;
out vec4 color;
uniform vec3 emission;           // ke
uniform vec3 ambient;            // La ka
uniform vec3 eye;
uniform float shininess;
uniform int light_count;
uniform vec4 light_position[4];  // w = 0: directional, xyz = L
uniform vec3 light_ambient[4];   // La,i ka
uniform vec3 light_diffuse[4];   // Ld kd
uniform vec3 light_specular[4];  // Ls ks
uniform vec3 light_attenuation[4];
uniform vec4 light_spot[4];      // xyz = D, w = cos(cutoff) (-2: no cone)
uniform float light_exponent[4];
void main() {
    vec3 p = world_position, n = normalize(world_normal);
    vec3 v = normalize(eye - p);
    vec3 sum = emission + ambient;
    for (int k = 0; k < light_count; ++k) {
        vec3 l = light_position[k].xyz;
        float f_att = 1.0;
        if (light_position[k].w != 0.0) {
            vec3 to_light = l - p;
            float d = length(to_light);
            l = to_light / d;
            vec3 c = light_attenuation[k];
            f_att = min(1.0 / (c.x + c.y * d + c.z * d * d), 1.0);
            float cos_angle = dot(-l, light_spot[k].xyz);
            if (light_spot[k].w > -1.5)
                f_att *= cos_angle >= light_spot[k].w ? pow(max(cos_angle, 0.0), light_exponent[k]) : 0.0;
        }
        sum += f_att * light_ambient[k];
        float n_dot_l = dot(n, l);
        if (n_dot_l > 0.0) {
            vec3 r = 2.0 * n_dot_l * n - l;
            float spec = pow(max(dot(r, v), 0.0), shininess);
            sum += f_att * (light_diffuse[k] * n_dot_l + light_specular[k] * spec);
        }
    }
    color = vec4(sum, 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        ADD_FAILURE() << log;
    }
    return shader;
}

Frame render_glsl(const Context& gl, const Material& mat, const Scene& scene, const Mesh& mesh) {
    clear();
    glEnable(GL_CULL_FACE);
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragment));
    glBindAttribLocation(program, 0, "position");
    glBindAttribLocation(program, 1, "normal");
    glLinkProgram(program);
    glUseProgram(program);
    glm::mat4 m = make_projection(scene.camera, kSide, kSide).world_to_clip;
    const float n = 0.01f, f = 1000.0f, a = (f + n) / (f - n), b = -2.0f * f * n / (f - n);
    for (int c = 0; c < 4; ++c) m[c][2] = a * m[c][3] + (c == 3 ? b : 0.0f);
    const auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    const auto vec = [](const glm::dvec3& v) { return glm::vec3(v); };
    glUniformMatrix4fv(at("world_to_clip"), 1, GL_FALSE, glm::value_ptr(m));
    glUniform3fv(at("emission"), 1, glm::value_ptr(vec(mat.emission)));
    glUniform3fv(at("ambient"), 1, glm::value_ptr(vec(scene.ambient * mat.ka)));
    glUniform3fv(at("eye"), 1, glm::value_ptr(vec(scene.camera.eye)));
    glUniform1f(at("shininess"), float(mat.shininess));
    std::vector<float> position, ambient, diffuse, specular, attenuation, spot, exponent;
    for (const Light& l : scene.lights) {
        const bool directional = l.type == LightType::directional;
        const glm::dvec3 p = directional ? -glm::normalize(l.direction) : l.position;
        position.insert(position.end(), {float(p.x), float(p.y), float(p.z), directional ? 0.0f : 1.0f});
        for (auto [out, value] : {std::pair{&ambient, l.intensity * l.ambient * mat.ka},
                                  {&diffuse, l.intensity * l.diffuse * mat.kd},
                                  {&specular, l.intensity * l.specular * mat.ks},
                                  {&attenuation, glm::dvec3(l.attenuation.c1, l.attenuation.c2, l.attenuation.c3)}})
            out->insert(out->end(), {float(value.x), float(value.y), float(value.z)});
        const glm::dvec3 d = glm::normalize(l.spot_direction);
        const bool cone = l.type == LightType::spot && l.spot_cutoff != kSpotCutoffOff;
        const float cos_cutoff = cone ? std::max(0.0f, float(std::cos(glm::radians(l.spot_cutoff)))) : -2.0f;
        spot.insert(spot.end(), {float(d.x), float(d.y), float(d.z), cos_cutoff});
        exponent.push_back(float(l.spot_exponent));
    }
    const GLsizei count = GLsizei(scene.lights.size());
    glUniform1i(at("light_count"), count);
    glUniform4fv(at("light_position"), count, position.data());
    glUniform3fv(at("light_ambient"), count, ambient.data());
    glUniform3fv(at("light_diffuse"), count, diffuse.data());
    glUniform3fv(at("light_specular"), count, specular.data());
    glUniform3fv(at("light_attenuation"), count, attenuation.data());
    glUniform4fv(at("light_spot"), count, spot.data());
    glUniform1fv(at("light_exponent"), count, exponent.data());
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, mesh.positions.data());
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, mesh.normals.data());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
    glDisableVertexAttribArray(0);
    glDisableVertexAttribArray(1);
    glUseProgram(0);
    glDeleteProgram(program);
    return gl.read();
}

Frame render_shadelab(const Material& mat, Scene scene, const Mesh& mesh) {
    scene.render.width = scene.render.height = kSide;
    Renderer renderer;
    const Image& image = renderer.render(mat, scene, mesh);
    Frame f;
    f.rgb.resize(std::size_t(kSide) * kSide * 3);
    f.covered.resize(std::size_t(kSide) * kSide);
    for (std::size_t k = 0; k < image.pixels.size(); ++k) {
        for (int c = 0; c < 3; ++c)
            f.rgb[3 * k + c] = static_cast<unsigned char>(std::lround(std::clamp(image.pixels[k][c], 0.0f, 1.0f) * 255.0f));
        f.covered[k] = renderer.depth()[k] > 0.0f;
    }
    return f;
}

struct Agreement {
    std::size_t compared = 0;
    int p99 = 0;      // the 99th percentile of the largest channel difference, in 1/255
    int brightest = 0;  // the largest channel value seen: the scene is not black
};

Agreement compare(const Frame& gl, const Frame& ours) {
    std::vector<int> differences;
    Agreement a;
    for (std::size_t k = 0; k < ours.covered.size(); ++k) {
        if (!(gl.covered[k] && ours.covered[k])) continue;
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(int(gl.rgb[3 * k + c]) - int(ours.rgb[3 * k + c])));
            a.brightest = std::max(a.brightest, int(ours.rgb[3 * k + c]));
        }
        differences.push_back(worst);
    }
    a.compared = differences.size();
    if (differences.empty()) return a;
    std::sort(differences.begin(), differences.end());
    a.p99 = differences[std::min(differences.size() - 1, differences.size() * 99 / 100)];
    return a;
}

// A dim material and lights, so that no vertex's colour exceeds 1 (OpenGL clamps each
// vertex's colour before interpolating; Shadelab interpolates radiance and clamps after).
Material dim_material() {
    Material m;
    m.ka = {0.3, 0.25, 0.2};
    m.kd = {0.5, 0.45, 0.3};
    m.ks = {0.3, 0.3, 0.3};
    m.shininess = 32;
    m.emission = {0.08, 0.02, 0.05};
    return m;
}

Light spot_light(double cutoff, double exponent) {
    Light l;
    l.type = LightType::spot;
    l.position = {0.5, 2.5, 3.0};
    l.spot_direction = -l.position;
    l.spot_cutoff = cutoff;
    l.spot_exponent = exponent;
    l.ambient = {0.1, 0.1, 0.15};
    l.diffuse = {0.8, 0.8, 0.7};
    l.specular = {0.6, 0.6, 0.6};
    return l;
}

Scene gouraud_scene() {
    Scene s;
    s.ambient = {0.1, 0.1, 0.1};
    s.render.shading = Shading::gouraud;
    s.render.specular_model = SpecularModel::blinn_phong;
    s.render.viewer = Viewer::local;
    s.camera.eye = {0.3, 0.8, 4.0};
    return s;
}

class OpenGL : public ::testing::Test {
protected:
    void SetUp() override {
        if (!gl.ok()) GTEST_SKIP() << "no OSMesa context";
    }
    void expect_agreement(const Frame& reference, const Material& mat, const Scene& scene, const Mesh& mesh) {
        const Agreement a = compare(reference, render_shadelab(mat, scene, mesh));
        EXPECT_GT(a.compared, std::size_t(kSide) * kSide / 8) << "the images hardly overlap";
        EXPECT_GT(a.brightest, 40) << "a black image proves nothing";
        EXPECT_LE(a.p99, 1) << "99th percentile of the difference, in 1/255";
    }
    Context gl;
    const Mesh sphere = make_uv_sphere(64, 128);
};

TEST_F(OpenGL, SpotLightsAtSeveralCutoffsAndExponentsMatchFixedFunction) {
    const Material mat = dim_material();
    for (const double cutoff : {15.0, 30.0, 60.0, 90.0, 180.0})
        for (const double exponent : {0.0, 8.0, 64.0}) {
            SCOPED_TRACE("cutoff " + std::to_string(cutoff) + ", exponent " + std::to_string(exponent));
            Scene scene = gouraud_scene();
            scene.lights = {spot_light(cutoff, exponent)};
            expect_agreement(render_fixed_function(gl, mat, scene, sphere), mat, scene, sphere);
        }
}

TEST_F(OpenGL, EmissionAndPerLightAmbientMatchFixedFunction) {
    Material mat = dim_material();
    mat.emission = {0.3, 0.1, 0.0};
    Scene scene = gouraud_scene();
    Light point;  // a point light with an ambient of its own, and a directional one
    point.position = {-2, 1, 3};
    point.ambient = {0.3, 0.2, 0.1};
    point.diffuse = {0.5, 0.5, 0.5};
    point.specular = {0.4, 0.4, 0.4};
    Light sun;
    sun.type = LightType::directional;
    sun.direction = {0.5, -1, -0.5};
    sun.ambient = {0.1, 0.2, 0.3};
    sun.diffuse = {0.2, 0.2, 0.3};
    sun.specular = {0.2, 0.2, 0.2};
    scene.lights = {point, sun};
    expect_agreement(render_fixed_function(gl, mat, scene, sphere), mat, scene, sphere);
}

TEST_F(OpenGL, UncappedAttenuationMatchesFixedFunction) {
    const Material mat = dim_material();
    Scene scene = gouraud_scene();
    scene.render.attenuation_limit = false;
    Light l = spot_light(kSpotCutoffOff, 0);
    l.type = LightType::point;
    l.position = {1, 1.5, 2};  // d from about 1.7 to 3.5: 1 / (...) from about 2.2 down to 0.8
    l.attenuation = {0.1, 0.1, 0.05};
    l.diffuse = {0.3, 0.3, 0.3};
    l.specular = {0.15, 0.15, 0.15};
    l.ambient = {0, 0, 0};
    scene.lights = {l};
    expect_agreement(render_fixed_function(gl, mat, scene, sphere), mat, scene, sphere);
    // And the cap where 1 / (...) <= 1 changes nothing: there GL is the capped model too.
    scene.render.attenuation_limit = true;
    scene.lights[0].attenuation = {1.0, 0.2, 0.1};
    expect_agreement(render_fixed_function(gl, mat, scene, sphere), mat, scene, sphere);
}

TEST_F(OpenGL, TwoSidedLightingOfAPlaneSeenFromBehindMatchesFixedFunction) {
    const Mesh plane = make_plane(24, 24);
    const Material mat = dim_material();
    Scene scene = gouraud_scene();
    scene.render.two_sided = true;
    scene.camera.eye = {0.5, 0.7, -3.0};  // behind the plane, which faces +z
    Light l = spot_light(45, 4);
    l.position = {0.3, 0.5, -2.0};
    l.spot_direction = {-0.1, -0.2, 1.0};
    scene.lights = {l};
    expect_agreement(render_fixed_function(gl, mat, scene, plane), mat, scene, plane);
    // Without two-sided lighting, the back of the plane is culled.
    scene.render.two_sided = false;
    const Frame culled = render_shadelab(mat, scene, plane);
    EXPECT_EQ(std::count(culled.covered.begin(), culled.covered.end(), true), 0);
}

TEST_F(OpenGL, PerPixelPhongWithSpotEmissionAndAmbientMatchesAShader) {
    const Material mat = dim_material();
    Scene scene = gouraud_scene();
    scene.render.shading = Shading::phong;
    scene.render.specular_model = SpecularModel::phong;
    Light sun;
    sun.type = LightType::directional;
    sun.ambient = {0.05, 0.05, 0.1};
    sun.diffuse = {0.2, 0.2, 0.2};
    sun.specular = {0, 0, 0};
    for (const double cutoff : {20.0, 45.0, 90.0}) {
        SCOPED_TRACE("cutoff " + std::to_string(cutoff));
        scene.lights = {spot_light(cutoff, 16), sun};
        expect_agreement(render_glsl(gl, mat, scene, sphere), mat, scene, sphere);
    }
}

}  // namespace
}  // namespace shadelab
