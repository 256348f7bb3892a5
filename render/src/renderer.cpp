#include "autoscan/render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "autoscan/render/overlay.h"
#include "autoscan/render/render_errors.h"

namespace autoscan::render {
namespace {

constexpr char kSoftwareEglHint[] =
    "no EGL display could be opened; install Mesa's software EGL (Debian: apt-get install "
    "libegl1 libegl-mesa0 libgl1-mesa-dri) or a GPU driver's EGL";

constexpr char kVertexShader[] = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
uniform mat4 view_proj;
uniform float point_size;
out vec3 v_normal;
out vec3 v_color;
void main() {
  gl_Position = view_proj * vec4(position, 1.0);
  gl_PointSize = point_size;
  v_normal = normal;
  v_color = color;
})";

// Lambert with a sky-lit ambient term; two-sided so that mesh winding never blacks a face out.
constexpr char kFragmentShader[] = R"(#version 450 core
in vec3 v_normal;
in vec3 v_color;
uniform vec3 sun;
uniform int lit;
out vec4 frag;
void main() {
  vec3 c = v_color;
  if (lit == 1) c *= 0.35 + 0.65 * abs(dot(normalize(v_normal), sun));
  frag = vec4(c, 1.0);
})";

// Interleaved vertex: position, normal, colour.
struct Vertex {
  float p[3];
  float n[3];
  float c[3];
};

GLuint Compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw RenderError(std::string("GL shader failed to compile: ") + log);
  }
  return shader;
}

// Eight flat-shaded faces of a diamond (an octahedron) around the marker's position.
void AppendDiamond(const MarkerItem& marker, std::vector<Vertex>& out) {
  const float r = marker.radius;
  const Eigen::Vector3f c = marker.position;
  const Eigen::Vector3f top = c + Eigen::Vector3f(0, 0, r), bottom = c - Eigen::Vector3f(0, 0, r);
  const Eigen::Vector3f ring[4] = {c + Eigen::Vector3f(r, 0, 0), c + Eigen::Vector3f(0, r, 0),
                                   c + Eigen::Vector3f(-r, 0, 0), c + Eigen::Vector3f(0, -r, 0)};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3f& a = ring[i];
    const Eigen::Vector3f& b = ring[(i + 1) % 4];
    for (const auto& [p, q, s] : {std::array{a, b, top}, std::array{b, a, bottom}}) {
      const Eigen::Vector3f n = (q - p).cross(s - p).normalized();
      for (const Eigen::Vector3f& v : {p, q, s}) {
        out.push_back({{v.x(), v.y(), v.z()},
                       {n.x(), n.y(), n.z()},
                       {marker.rgb.x(), marker.rgb.y(), marker.rgb.z()}});
      }
    }
  }
}

bool HasExtension(const char* list, const char* name) {
  return list != nullptr && std::strstr(list, name) != nullptr;
}

}  // namespace

struct Renderer::Gl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint fbo = 0, color = 0, depth = 0, program = 0, vao = 0, vbo = 0;
  int width = 0, height = 0;
  std::vector<Vertex> vertices;  // reused upload buffer

  // Tries one display: initialise, bind desktop GL, make a 4.5 core context current.
  bool Open(EGLDisplay d) {
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, nullptr, nullptr)) return false;
    if (!eglBindAPI(EGL_OPENGL_API)) return false;
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (c == EGL_NO_CONTEXT) {
      eglTerminate(d);
      return false;
    }
    if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
      eglDestroyContext(d, c);
      eglTerminate(d);
      return false;
    }
    display = d;
    context = c;
    return true;
  }

  // A GPU's EGL device first (unless AUTOSCAN_EGL=software), then Mesa's surfaceless platform.
  void OpenDisplay() {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) throw RenderError(kSoftwareEglHint);
    const char* force = std::getenv("AUTOSCAN_EGL");
    const bool software_only = force != nullptr && std::string(force) == "software";
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!software_only && query_devices != nullptr && query_device_string != nullptr) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (query_devices(16, devices, &count)) {
        for (EGLint i = 0; i < count; ++i) {
          const char* extensions = query_device_string(devices[i], EGL_EXTENSIONS);
          if (HasExtension(extensions, "EGL_MESA_device_software")) continue;
          if (Open(get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr))) return;
        }
      }
    }
    if (Open(get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr))) return;
    throw RenderError(kSoftwareEglHint);
  }

  void CreateTargets() {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("GL framebuffer of " + std::to_string(width) + " x " +
                        std::to_string(height) + " is incomplete");
    }
    const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw RenderError("GL program failed to link");
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    for (GLuint a = 0; a < 3; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                            reinterpret_cast<void*>(a * 3 * sizeof(float)));
    }
  }

  void Draw(GLenum mode, bool lit, float point_size) {
    if (vertices.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STREAM_DRAW);
    glUniform1i(glGetUniformLocation(program, "lit"), lit ? 1 : 0);
    glUniform1f(glGetUniformLocation(program, "point_size"), point_size);
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
  }

  ~Gl() {
    if (display == EGL_NO_DISPLAY) return;
    if (program != 0) {
      glDeleteProgram(program);
      glDeleteBuffers(1, &vbo);
      glDeleteVertexArrays(1, &vao);
      glDeleteRenderbuffers(1, &color);
      glDeleteRenderbuffers(1, &depth);
      glDeleteFramebuffers(1, &fbo);
    }
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    // No eglTerminate: the display is shared by every Renderer of the process (EGL hands out one
    // per platform) and Mesa would unload its driver, leaving the driver's own small leaks
    // unattributable for LeakSanitizer. The display goes with the process.
    eglReleaseThread();
  }
};

Renderer::Renderer(int width, int height) : gl_(std::make_unique<Gl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw RenderInputError("image size " + std::to_string(width) + " x " + std::to_string(height) +
                           ": width and height must be in [16, 8192]");
  }
  gl_->width = width;
  gl_->height = height;
  gl_->OpenDisplay();
  gl_->CreateTargets();
}

Renderer::~Renderer() = default;

int Renderer::width() const { return gl_->width; }
int Renderer::height() const { return gl_->height; }

std::string Renderer::Description() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("GL ") + (version ? version : "?") + " / " + (renderer ? renderer : "?");
}

Image Renderer::Render(const Scene& scene, const Camera& camera) {
  Gl& im = *gl_;
  if (camera.width != im.width || camera.height != im.height) {
    throw RenderInputError("camera is " + std::to_string(camera.width) + " x " +
                           std::to_string(camera.height) + " but the renderer " +
                           std::to_string(im.width) + " x " + std::to_string(im.height));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  glViewport(0, 0, im.width, im.height);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glClearColor(scene.sky.x(), scene.sky.y(), scene.sky.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(im.program);
  const Eigen::Matrix4f view_proj = camera.ViewProjection();
  glUniformMatrix4fv(glGetUniformLocation(im.program, "view_proj"), 1, GL_FALSE, view_proj.data());
  glUniform3fv(glGetUniformLocation(im.program, "sun"), 1, scene.sun.data());
  glBindVertexArray(im.vao);
  glBindBuffer(GL_ARRAY_BUFFER, im.vbo);

  // Meshes: flat-shaded, so each triangle gets its own three vertices and face normal.
  im.vertices.clear();
  for (const MeshItem& m : scene.meshes) {
    for (const auto& t : m.triangles) {
      const Eigen::Vector3f a = m.X_WM * m.vertices[t[0]], b = m.X_WM * m.vertices[t[1]],
                            c = m.X_WM * m.vertices[t[2]];
      const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
      for (const Eigen::Vector3f& p : {a, b, c}) {
        im.vertices.push_back(
            {{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {m.rgb.x(), m.rgb.y(), m.rgb.z()}});
      }
    }
  }
  for (const MarkerItem& marker : scene.markers) AppendDiamond(marker, im.vertices);
  im.Draw(GL_TRIANGLES, true, 1.0f);
  for (const PointItem& pts : scene.points) {
    if (pts.colors.size() != pts.positions.size()) {
      throw RenderError("point set with " + std::to_string(pts.positions.size()) +
                        " positions has " + std::to_string(pts.colors.size()) +
                        " colours; give one per point");
    }
    im.vertices.clear();
    for (std::size_t i = 0; i < pts.positions.size(); ++i) {
      const Eigen::Vector3f& p = pts.positions[i];
      const Eigen::Vector3f& c = pts.colors[i];
      im.vertices.push_back({{p.x(), p.y(), p.z()}, {0, 0, 1}, {c.x(), c.y(), c.z()}});
    }
    im.Draw(GL_POINTS, false, pts.size_px);
  }
  for (const LineItem& line : scene.lines) {
    im.vertices.clear();
    for (const Eigen::Vector3f& p : line.points) {
      im.vertices.push_back(
          {{p.x(), p.y(), p.z()}, {0, 0, 1}, {line.rgb.x(), line.rgb.y(), line.rgb.z()}});
    }
    glLineWidth(line.width_px);
    im.Draw(GL_LINE_STRIP, false, 1.0f);
  }
  glLineWidth(1.0f);

  Image image;
  image.width = im.width;
  image.height = im.height;
  image.rgb.resize(static_cast<std::size_t>(im.width) * im.height * 3);
  std::vector<std::uint8_t> flipped(image.rgb.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, im.width, im.height, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
  // GL rows start at the bottom; images at the top.
  const std::size_t row = static_cast<std::size_t>(im.width) * 3;
  for (int y = 0; y < im.height; ++y) {
    std::memcpy(&image.rgb[static_cast<std::size_t>(y) * row],
                &flipped[static_cast<std::size_t>(im.height - 1 - y) * row], row);
  }
  DrawOverlay(image, scene.overlay);
  return image;
}

}  // namespace autoscan::render
