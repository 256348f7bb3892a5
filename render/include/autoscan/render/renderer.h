#pragma once
/// Off-screen OpenGL rendering through EGL: no display, no window.

#include <memory>
#include <string>

#include "autoscan/render/image.h"
#include "autoscan/render/scene.h"

namespace autoscan::render {

/// An EGL display and a desktop GL 4.5 core context drawing into an offscreen framebuffer.
/// Uses a GPU's EGL device when there is one, else Mesa's software renderer (surfaceless).
/// One per thread; not copyable.
class Renderer {
 public:
  /// Throws RenderError naming the Debian packages that provide software EGL when no EGL
  /// display can be opened, RenderInputError for a size outside [16, 8192].
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// "GL 4.5 (Core Profile) Mesa ... / llvmpipe ...".
  std::string Description() const;
  int width() const;
  int height() const;
  /// Draws the scene from the camera (whose size must match) and reads the image back.
  Image Render(const Scene& scene, const Camera& camera);

 private:
  struct Gl;  // the EGL display and context, the framebuffer and the shaders
  std::unique_ptr<Gl> gl_;
};

}  // namespace autoscan::render
