#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

#include <EGL/egl.h>
#include <EGL/eglext.h>
// glvnd's libOpenGL exports every core entry point up to 4.5, so no loader.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace eugene::render {
namespace {

using core::Vec3;

core::Error gl_error(const std::string& what) {
  return core::Error{core::ErrorCode::kInternal, "render: " + what, {}, 0};
}

std::string egl_code() {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", static_cast<unsigned>(eglGetError()));
  return text;
}

// One display per process: eglTerminate would pull it from under every other
// renderer, so it stays initialised until exit.
core::Result<EGLDisplay> egl_display() {
  static std::mutex mutex;
  static std::optional<core::Result<EGLDisplay>> cached;
  const std::lock_guard lock(mutex);
  if (cached) return *cached;
  const auto remember = [&](core::Result<EGLDisplay> r) {
    cached = r;
    return r;
  };
  const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (extensions == nullptr || std::strstr(extensions, "EGL_MESA_platform_surfaceless") == nullptr)
    return remember(std::unexpected(gl_error(
        "EGL has no EGL_MESA_platform_surfaceless (install Mesa's libegl-mesa0 and libgl1-mesa-dri)")));
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr)
    return remember(std::unexpected(gl_error("EGL lacks eglGetPlatformDisplayEXT")));
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY)
    return remember(std::unexpected(gl_error("no surfaceless EGL display (" + egl_code() + ")")));
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE)
    return remember(std::unexpected(gl_error("eglInitialize failed (" + egl_code() + ")")));
  return remember(display);
}

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec3 v_world;
void main() {
  v_normal = a_normal;
  v_world = a_position;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

// The floor is unlit: its colour and the grid's are exactly the style's.
// Grid lines are about 2 px wide (from the screen-space derivative) and fade
// out where a pixel covers more than ~0.1 m of floor, before they would alias.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
uniform vec3 u_colour;
uniform vec3 u_grid;
uniform int u_floor;
uniform vec3 u_key;
uniform vec3 u_fill;
out vec4 o_colour;
void main() {
  if (u_floor == 1) {
    vec2 p = v_world.xy;
    vec2 w = max(fwidth(p), vec2(1e-6));
    vec2 d = abs(fract(p - 0.5) - 0.5) / w;
    float line = clamp(1.0 - min(d.x, d.y), 0.0, 1.0);
    float fade = clamp(1.0 - (max(w.x, w.y) - 0.1) / 0.2, 0.0, 1.0);
    o_colour = vec4(mix(u_colour, u_grid, line * fade), 1.0);
    return;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float key = clamp((dot(n, u_key) + 0.35) / 1.35, 0.0, 1.0);
  float fill = max(dot(n, u_fill), 0.0);
  float ambient = 0.30 + 0.10 * n.z;
  o_colour = vec4(min(u_colour * (ambient + 0.62 * key + 0.18 * fill), vec3(1.0)), 1.0);
}
)";

core::Result<GLuint> compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    return std::unexpected(gl_error(std::string("shader compile failed: ") + log));
  }
  return shader;
}

Eigen::Vector3f colour(exporters::Rgb c) { return Eigen::Vector3f(c.r, c.g, c.b) / 255.0f; }

exporters::Rgb material_colour(const RenderStyle& style, Material material) {
  switch (material) {
    case Material::kFloor:
      return style.floor;
    case Material::kActor:
      return style.actor;
    case Material::kObject:
      return style.object;
    case Material::kEnvironment:
      break;
  }
  return style.environment;
}

struct Draw {
  GLsizei first = 0, count = 0;  // [indices]
  Eigen::Vector3f colour;
  bool floor = false;
};

}  // namespace

struct Renderer::Gl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;  // only when surfaceless contexts are refused
  GLuint fbo_ms = 0, colour_ms = 0, depth_ms = 0, fbo = 0, colour = 0;
  GLuint program = 0, vao = 0, vbo = 0, ebo = 0;
  GLint u_view_projection = -1, u_colour = -1, u_grid = -1, u_floor = -1, u_key = -1, u_fill = -1;

  bool make_current() const { return eglMakeCurrent(display, surface, surface, context) == EGL_TRUE; }

  ~Gl() {
    if (context == EGL_NO_CONTEXT) return;
    if (make_current()) {
      const GLuint buffers[] = {vbo, ebo};
      glDeleteBuffers(2, buffers);
      glDeleteVertexArrays(1, &vao);
      glDeleteProgram(program);
      const GLuint framebuffers[] = {fbo_ms, fbo};
      glDeleteFramebuffers(2, framebuffers);
      const GLuint renderbuffers[] = {colour_ms, depth_ms, colour};
      glDeleteRenderbuffers(3, renderbuffers);
    }
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    eglDestroyContext(display, context);
  }
};

std::pair<double, double> clip_planes(const scenes::Camera& camera) {
  const double scale = std::max(1.0, (camera.target - camera.eye).norm() / 20.0);
  return {0.05 * scale, 1000.0 * scale};
}

Eigen::Matrix4d view_projection(const scenes::Camera& camera, double aspect) {
  const core::Vec3 forward = (camera.target - camera.eye).normalized();
  // Straight up or down: keep +Y as the screen's up instead of Z.
  const core::Vec3 up = std::abs(forward.z()) > 0.999 ? core::Vec3::UnitY() : core::Vec3::UnitZ();
  const core::Vec3 side = forward.cross(up).normalized();
  const core::Vec3 true_up = side.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -side.dot(camera.eye);
  view(1, 3) = -true_up.dot(camera.eye);
  view(2, 3) = forward.dot(camera.eye);
  const auto [near, far] = clip_planes(camera);
  const double f = 1.0 / std::tan(camera.fov / 2.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far + near) / (near - far);
  projection(2, 3) = 2.0 * far * near / (near - far);
  projection(3, 2) = -1.0;
  return projection * view;
}

std::optional<Eigen::Vector2d> project(const scenes::Camera& camera, int width, int height,
                                       const core::Vec3& point) {
  const Eigen::Vector4d clip =
      view_projection(camera, static_cast<double>(width) / height) * point.homogeneous();
  if (clip.w() < clip_planes(camera).first) return std::nullopt;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2d((x + 1.0) / 2.0 * width, (1.0 - y) / 2.0 * height);
}

scenes::Camera auto_camera(const Bounds& bounds, double aspect) {
  scenes::Camera camera;
  camera.name = "auto";
  camera.fov = core::deg_to_rad(40.0);
  core::Vec3 centre(0.0, 0.0, 1.0);
  double radius = 2.0;
  if (!bounds.empty) {
    centre = (bounds.min + bounds.max) / 2.0;
    radius = std::max(0.5 * (bounds.max - bounds.min).norm(), 0.25);
  }
  const double azimuth = core::deg_to_rad(-60.0), elevation = core::deg_to_rad(20.0);
  const core::Vec3 direction(std::cos(azimuth) * std::cos(elevation), std::sin(azimuth) * std::cos(elevation),
                             std::sin(elevation));
  const double half_vertical = camera.fov / 2.0;
  const double half_horizontal = std::atan(std::tan(half_vertical) * aspect);
  const double distance = 1.1 * radius / std::sin(std::min(half_vertical, half_horizontal));
  camera.target = centre;
  camera.eye = centre + distance * direction;
  return camera;
}

Renderer::Renderer(RenderSettings settings, std::unique_ptr<Gl> gl)
    : settings_(std::move(settings)), gl_(std::move(gl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

core::Result<Renderer> Renderer::create(const RenderSettings& settings) {
  if (settings.width < 16 || settings.width > 8192 || settings.height < 16 || settings.height > 8192)
    return core::fail(core::ErrorCode::kBadInput, "render: image size must be 16..8192 x 16..8192 px");
  auto display = egl_display();
  if (!display) return std::unexpected(display.error());
  auto gl = std::make_unique<Gl>();
  gl->display = *display;

  const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(gl->display, config_attributes, &config, 1, &configs) != EGL_TRUE || configs < 1)
    return std::unexpected(gl_error("no EGL config with pbuffer and OpenGL support (" + egl_code() + ")"));
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
    return std::unexpected(gl_error("eglBindAPI(OpenGL) failed (" + egl_code() + ")"));
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  gl->context = eglCreateContext(gl->display, config, EGL_NO_CONTEXT, context_attributes);
  if (gl->context == EGL_NO_CONTEXT)
    return std::unexpected(gl_error("no OpenGL 3.3 core context (" + egl_code() + ")"));
  if (!gl->make_current()) {
    // Drivers without EGL_KHR_surfaceless_context need some surface bound.
    const EGLint pbuffer_attributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    gl->surface = eglCreatePbufferSurface(gl->display, config, pbuffer_attributes);
    if (gl->surface == EGL_NO_SURFACE || !gl->make_current())
      return std::unexpected(gl_error("eglMakeCurrent failed (" + egl_code() + ")"));
  }

  GLint max_size = 0, max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (settings.width > max_size || settings.height > max_size)
    return std::unexpected(gl_error("image larger than the driver's " + std::to_string(max_size) + " px"));
  const GLsizei samples = std::clamp(settings.samples, 1, std::max(1, max_samples));

  glGenFramebuffers(1, &gl->fbo_ms);
  glGenRenderbuffers(1, &gl->colour_ms);
  glGenRenderbuffers(1, &gl->depth_ms);
  glBindFramebuffer(GL_FRAMEBUFFER, gl->fbo_ms);
  glBindRenderbuffer(GL_RENDERBUFFER, gl->colour_ms);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, settings.width, settings.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl->colour_ms);
  glBindRenderbuffer(GL_RENDERBUFFER, gl->depth_ms);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, settings.width,
                                   settings.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, gl->depth_ms);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return std::unexpected(gl_error("multisampled framebuffer incomplete"));
  glGenFramebuffers(1, &gl->fbo);
  glGenRenderbuffers(1, &gl->colour);
  glBindFramebuffer(GL_FRAMEBUFFER, gl->fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, gl->colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, settings.width, settings.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl->colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return std::unexpected(gl_error("resolve framebuffer incomplete"));

  auto vertex = compile(GL_VERTEX_SHADER, kVertexShader);
  if (!vertex) return std::unexpected(vertex.error());
  auto fragment = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  if (!fragment) {
    glDeleteShader(*vertex);
    return std::unexpected(fragment.error());
  }
  gl->program = glCreateProgram();
  glAttachShader(gl->program, *vertex);
  glAttachShader(gl->program, *fragment);
  glLinkProgram(gl->program);
  glDeleteShader(*vertex);
  glDeleteShader(*fragment);
  GLint linked = GL_FALSE;
  glGetProgramiv(gl->program, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) return std::unexpected(gl_error("shader link failed"));
  gl->u_view_projection = glGetUniformLocation(gl->program, "u_view_projection");
  gl->u_colour = glGetUniformLocation(gl->program, "u_colour");
  gl->u_grid = glGetUniformLocation(gl->program, "u_grid");
  gl->u_floor = glGetUniformLocation(gl->program, "u_floor");
  gl->u_key = glGetUniformLocation(gl->program, "u_key");
  gl->u_fill = glGetUniformLocation(gl->program, "u_fill");

  glGenVertexArrays(1, &gl->vao);
  glGenBuffers(1, &gl->vbo);
  glGenBuffers(1, &gl->ebo);
  glBindVertexArray(gl->vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl->vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl->ebo);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return std::unexpected(gl_error("OpenGL setup failed (error " + std::to_string(error) + ")"));
  RenderSettings kept = settings;
  kept.samples = samples;
  return Renderer(std::move(kept), std::move(gl));
}

core::Result<Image> Renderer::render(const std::vector<const RenderMesh*>& meshes,
                                     const scenes::Camera& camera) {
  if (!camera.eye.allFinite() || !camera.target.allFinite() || (camera.target - camera.eye).norm() < 1e-9 ||
      !(camera.fov > 0.0 && camera.fov < core::kPi))
    return core::fail(core::ErrorCode::kBadInput, "render: camera '" + camera.name + "' is degenerate");
  if (!gl_->make_current()) return std::unexpected(gl_error("eglMakeCurrent failed (" + egl_code() + ")"));
  const int width = settings_.width, height = settings_.height;
  const RenderStyle& style = settings_.style;

  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Draw> draws;
  const auto add_vertex = [&](const core::Vec3& p, const core::Vec3& n) {
    for (double v : {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()}) vertices.push_back(static_cast<float>(v));
  };
  // The floor plane: a square around the target's foot point, wide enough
  // that its edge is far beyond anything framed.
  {
    const double half = std::max(50.0, 4.0 * (camera.eye - camera.target).norm());
    const core::Vec3 c(camera.target.x(), camera.target.y(), 0.0);
    for (const auto& [dx, dy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      add_vertex(c + core::Vec3(dx * half, dy * half, 0.0), core::Vec3::UnitZ());
    indices.insert(indices.end(), {0, 1, 2, 0, 2, 3});
    draws.push_back({0, 6, colour(style.floor), true});
  }
  for (const RenderMesh* mesh : meshes) {
    const auto base = static_cast<std::uint32_t>(vertices.size() / 6);
    for (std::size_t i = 0; i < mesh->positions.size(); ++i) add_vertex(mesh->positions[i], mesh->normals[i]);
    const auto first = static_cast<GLsizei>(indices.size());
    for (const auto& t : mesh->triangles)
      for (std::uint32_t i : t) indices.push_back(base + i);
    draws.push_back({first, static_cast<GLsizei>(indices.size()) - first,
                     colour(material_colour(style, mesh->material)), false});
  }

  const Eigen::Matrix4f vp = view_projection(camera, static_cast<double>(width) / height).cast<float>();
  // Lights follow the camera so every view is lit alike: the key from above
  // the camera's left shoulder, the fill low from the right.
  const core::Vec3 back = (camera.eye - camera.target).normalized();
  const core::Vec3 right =
      (-back).cross(std::abs(back.z()) > 0.999 ? core::Vec3::UnitY() : core::Vec3::UnitZ()).normalized();
  const Eigen::Vector3f key =
      (-0.5 * right + 0.5 * back + 1.0 * core::Vec3::UnitZ()).normalized().cast<float>();
  const Eigen::Vector3f fill =
      (0.7 * right + 0.4 * back + 0.15 * core::Vec3::UnitZ()).normalized().cast<float>();

  glBindFramebuffer(GL_FRAMEBUFFER, gl_->fbo_ms);
  glViewport(0, 0, width, height);
  const Eigen::Vector3f sky = colour(style.sky);
  glClearColor(sky.x(), sky.y(), sky.z(), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // files may wind faces either way; the shader flips back faces
  glEnable(GL_MULTISAMPLE);

  glUseProgram(gl_->program);
  glBindVertexArray(gl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl_->ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STREAM_DRAW);
  glUniformMatrix4fv(gl_->u_view_projection, 1, GL_FALSE, vp.data());
  glUniform3fv(gl_->u_grid, 1, colour(style.grid).data());
  glUniform3fv(gl_->u_key, 1, key.data());
  glUniform3fv(gl_->u_fill, 1, fill.data());
  for (const Draw& draw : draws) {
    if (draw.count == 0) continue;
    glUniform3fv(gl_->u_colour, 1, draw.colour.data());
    glUniform1i(gl_->u_floor, draw.floor ? 1 : 0);
    // The plane wins over coplanar floor-box tops, so the grid stays visible.
    if (draw.floor) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(-1.0f, -1.0f);
    }
    glDrawElements(
        GL_TRIANGLES, draw.count, GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(draw.first) * sizeof(std::uint32_t)));
    if (draw.floor) glDisable(GL_POLYGON_OFFSET_FILL);
  }

  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->fbo_ms);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->fbo);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * height * 3);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return std::unexpected(gl_error("drawing failed (OpenGL error " + std::to_string(error) + ")"));
  Image image(width, height);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(image.at(0, y), bottom_up.data() + static_cast<std::size_t>(height - 1 - y) * row, row);
  return image;
}

core::Result<Image> Renderer::render(const RenderScene& scene, int frame, const scenes::Camera& camera) {
  const std::vector<RenderMesh> posed = scene.posed(frame);
  std::vector<const RenderMesh*> meshes;
  for (const RenderMesh& mesh : scene.fixed) meshes.push_back(&mesh);
  for (const RenderMesh& mesh : posed) meshes.push_back(&mesh);
  return render(meshes, camera);
}

}  // namespace eugene::render
