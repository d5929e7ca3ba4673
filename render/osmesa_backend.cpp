// The OSMesa back end: a Mesa software context (llvmpipe or softpipe, chosen by Mesa from
// GALLIUM_DRIVER) drawing with the fixed-function pipeline into a framebuffer object.
//
// Orientation: OpenGL counts window rows from the bottom and glReadPixels returns the
// bottom row first. The projection below maps the Canvas' y-down pixel coordinates onto
// window rows directly (picture row 0 is window row 0), so the rows come back top row
// first with no copy; the pictures are the same as drawing upright and flipping.
//
// Threads: OSMesa makes a context current per thread. Every Canvas owns its own context
// and makes it current before each use, so several canvases work at the same time on
// different threads (one canvas per thread at a time), and several canvases may take turns
// on one thread. Context creation and destruction are serialised (Mesa's OSMesa front end
// initialises shared state on first use).
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "render/backend.hpp"

namespace render {
namespace {

// llvmpipe allocates and frees its per-frame scene memory (bins, vertex uploads) every
// picture. With glibc's default thresholds the freed top of the heap is handed back to the
// kernel and faulted in again next frame: measured 24 ms instead of 14 ms of CPU per
// 1280×832 picture. Keeping freed memory in the process (as a long-running renderer wants
// anyway) removes that; it changes no result, only when memory returns to the kernel.
void keep_freed_memory() {
#ifdef __GLIBC__
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
  });
#endif
}

std::mutex& context_mutex() {
  static std::mutex m;
  return m;
}

// GL entry points beyond OpenGL 1.1 come through OSMesaGetProcAddress.
struct GlExt {
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
  PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC RenderbufferStorageMultisample = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
  PFNGLBLITFRAMEBUFFERPROC BlitFramebuffer = nullptr;
  PFNGLBLENDFUNCSEPARATEPROC BlendFuncSeparate = nullptr;
};

template <class F>
void load(F& f, const char* name) {
  f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
  if (!f) throw RenderError(std::string("OSMesa: the OpenGL function ") + name + " is missing");
}

class OsMesaBackend final : public Backend {
 public:
  OsMesaBackend(int width, int height, int samples) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
      throw RenderError("OSMesa: bad canvas size " + std::to_string(width) + "x" + std::to_string(height));
    keep_freed_memory();
    {
      std::lock_guard<std::mutex> lock(context_mutex());
      ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    }
    if (!ctx_) throw RenderError("OSMesa: cannot create a context (is libOSMesa's Gallium driver installed?)");
    try {
      make_current();
      load(gl_.GenFramebuffers, "glGenFramebuffers");
      load(gl_.DeleteFramebuffers, "glDeleteFramebuffers");
      load(gl_.BindFramebuffer, "glBindFramebuffer");
      load(gl_.GenRenderbuffers, "glGenRenderbuffers");
      load(gl_.DeleteRenderbuffers, "glDeleteRenderbuffers");
      load(gl_.BindRenderbuffer, "glBindRenderbuffer");
      load(gl_.RenderbufferStorageMultisample, "glRenderbufferStorageMultisample");
      load(gl_.FramebufferRenderbuffer, "glFramebufferRenderbuffer");
      load(gl_.CheckFramebufferStatus, "glCheckFramebufferStatus");
      load(gl_.BlitFramebuffer, "glBlitFramebuffer");
      load(gl_.BlendFuncSeparate, "glBlendFuncSeparate");
      const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      renderer_ = r ? r : "unknown";

      GLint max_samples = 0;
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
      samples_ = samples > 1 ? std::min(samples, static_cast<int>(max_samples)) : 0;
      if (samples_ < 2) samples_ = 0;

      gl_.GenFramebuffers(2, fbo_);
      gl_.GenRenderbuffers(2, rbo_);
      attach(fbo_[1], rbo_[1], 0);  // the single-sample picture that is read back
      if (samples_ > 0) attach(fbo_[0], rbo_[0], samples_);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo());

      glViewport(0, 0, width_, height_);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glOrtho(0.0, width_, 0.0, height_, -1.0, 1.0);  // y-down pixels onto window rows, see above
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glDisable(GL_DEPTH_TEST);
      glDisable(GL_CULL_FACE);
      glDisable(GL_DITHER);
      glEnable(GL_BLEND);
      // Straight-alpha source-over; destination alpha accumulates coverage the same way.
      gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glShadeModel(GL_SMOOTH);
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glEnable(GL_TEXTURE_2D);
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      check("setting up");
      ready_ = true;
      // Leave nothing current: a canvas made on one thread and handed to a worker must not
      // stay current here as well (the first call on the worker makes it current there).
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    } catch (...) {
      destroy();
      throw;
    }
  }

  ~OsMesaBackend() override { destroy(); }

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string renderer() const override { return renderer_; }

  void clear(Color c) override {
    make_current();
    flush();
    glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  // Plain triangles sample the atlas' always-covered texel, so plain and glyph triangles
  // share one texturing state and go to GL in one draw call per picture: each separate
  // draw costs llvmpipe a vertex upload into fresh memory (measured: 90 draws took about
  // 30 ms of page faults and copies per 1280×832 frame).
  // A scissored clear: llvmpipe fills whole tiles without running a fragment shader, about
  // ten times faster than blending two triangles over the same area.
  void clear_rect(int x0, int y0, int x1, int y1, Color c) override {
    x0 = std::clamp(x0, 0, width_);
    x1 = std::clamp(x1, 0, width_);
    y0 = std::clamp(y0, 0, height_);
    y1 = std::clamp(y1, 0, height_);
    if (x1 <= x0 || y1 <= y0) return;
    make_current();
    flush();
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, x1 - x0, y1 - y0);  // window rows = picture rows, see the top of the file
    glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }

  // Same-size, same-format blits are plain copies in llvmpipe (no fragment shading).
  void store_copy() override {
    make_current();
    flush();
    if (!copy_fbo_) {
      gl_.GenFramebuffers(1, &copy_fbo_);
      gl_.GenRenderbuffers(1, &copy_rbo_);
      attach(copy_fbo_, copy_rbo_, samples_);
    }
    blit(draw_fbo(), copy_fbo_);
    has_copy_ = true;
    check("storing a copy");
  }

  bool restore_copy() override {
    if (!has_copy_) return false;
    make_current();
    pending_.clear();  // anything queued would be drawn over by the copy anyway
    pending_index_.clear();
    blit(copy_fbo_, draw_fbo());
    return true;
  }

  void triangles(const Vertex* v, std::size_t nv, const std::uint32_t* index, std::size_t ni) override {
    if (ni == 0) return;
    ensure_atlas();
    const std::size_t at = pending_.size();
    append(v, nv, index, ni);
    const float row = static_cast<float>(atlas_size_) + 0.5f;
    for (std::size_t i = at; i < pending_.size(); ++i) {
      pending_[i].u = 0.5f;
      pending_[i].v = row;
    }
  }
  void atlas_triangles(const Vertex* v, std::size_t nv, const std::uint32_t* index, std::size_t ni) override {
    if (ni == 0) return;
    ensure_atlas();
    append(v, nv, index, ni);
  }

  void reset_atlas(int size) override {
    make_current();
    flush();
    if (!atlas_) glGenTextures(1, &atlas_);
    glBindTexture(GL_TEXTURE_2D, atlas_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    // size × size glyph texels, then one extra row of full coverage for plain triangles.
    std::vector<std::uint8_t> texels(static_cast<std::size_t>(size) * (size + 1), 0);
    std::fill(texels.end() - size, texels.end(), std::uint8_t{255});
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, size, size + 1, 0, GL_ALPHA, GL_UNSIGNED_BYTE, texels.data());
    // Texture coordinates arrive in texels.
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScaled(1.0 / size, 1.0 / (size + 1), 1.0);
    glMatrixMode(GL_MODELVIEW);
    atlas_size_ = size;
    check("creating the glyph atlas");
  }

  void upload_atlas(int x, int y, int w, int h, const std::uint8_t* data, int pitch) override {
    if (w <= 0 || h <= 0) return;
    make_current();
    // Queued glyphs only use texels written earlier; GL orders the upload after them anyway.
    glBindTexture(GL_TEXTURE_2D, atlas_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, pitch);
    glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, w, h, GL_ALPHA, GL_UNSIGNED_BYTE, data);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }

  void read(Image& out) override {
    make_current();
    flush();
    if (samples_ > 0) {
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_[0]);
      gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_[1]);
      gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_[1]);
    }
    out.width = width_;
    out.height = height_;
    out.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    if (samples_ > 0) gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_[0]);
    check("reading the picture");
  }

 private:
  GLuint draw_fbo() const { return samples_ > 0 ? fbo_[0] : fbo_[1]; }

  void blit(GLuint from, GLuint to) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, from);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo());
  }

  void attach(GLuint fbo, GLuint rbo, int samples) {
    gl_.BindRenderbuffer(GL_RENDERBUFFER, rbo);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width_, height_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo);
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("OSMesa: the " + std::to_string(width_) + "x" + std::to_string(height_) + " framebuffer (" +
                        std::to_string(samples) + " samples) is incomplete (status 0x" + hex(status) + ")");
  }

  static std::string hex(unsigned v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%x", v);
    return buf;
  }

  void check(const char* what) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) throw RenderError(std::string("OSMesa: GL error 0x") + hex(e) + " while " + what);
  }

  void make_current() {
    if (OSMesaGetCurrentContext() == ctx_) return;
    // The context draws into its framebuffer object; the window buffer is a token 1×1.
    if (!OSMesaMakeCurrent(ctx_, token_, GL_UNSIGNED_BYTE, 1, 1))
      throw RenderError("OSMesa: cannot make the context current");
    // Binding a window buffer may reset the drawing target on some Mesa versions: restore it.
    if (ready_) {
      gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo());
      glViewport(0, 0, width_, height_);
    }
  }

  void append(const Vertex* v, std::size_t nv, const std::uint32_t* index, std::size_t ni) {
    const auto base = static_cast<std::uint32_t>(pending_.size());
    pending_.insert(pending_.end(), v, v + nv);
    const std::size_t at = pending_index_.size();
    pending_index_.insert(pending_index_.end(), index, index + ni);
    for (std::size_t i = at; i < pending_index_.size(); ++i) pending_index_[i] += base;
  }

  void ensure_atlas() {
    if (atlas_size_ == 0) reset_atlas(kPlainAtlasSize);
  }

  void flush() {
    if (pending_index_.empty()) return;
    make_current();
    const Vertex* v = pending_.data();
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v->x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v->r);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &v->u);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(pending_index_.size()), GL_UNSIGNED_INT, pending_index_.data());
    // Client arrays are read during the call; the vectors may be reused.
    pending_.clear();
    pending_index_.clear();
  }

  void destroy() {
    if (!ctx_) return;
    if (OSMesaGetCurrentContext() != ctx_) OSMesaMakeCurrent(ctx_, token_, GL_UNSIGNED_BYTE, 1, 1);
    if (atlas_) glDeleteTextures(1, &atlas_);
    if (gl_.DeleteFramebuffers && fbo_[0]) gl_.DeleteFramebuffers(2, fbo_);
    if (gl_.DeleteRenderbuffers && rbo_[0]) gl_.DeleteRenderbuffers(2, rbo_);
    if (copy_fbo_) gl_.DeleteFramebuffers(1, &copy_fbo_);
    if (copy_rbo_) gl_.DeleteRenderbuffers(1, &copy_rbo_);
    std::lock_guard<std::mutex> lock(context_mutex());
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
    ctx_ = nullptr;
  }

  int width_, height_;
  int samples_ = 0;
  OSMesaContext ctx_ = nullptr;
  unsigned char token_[4] = {0, 0, 0, 0};
  GlExt gl_;
  GLuint fbo_[2] = {0, 0};
  GLuint rbo_[2] = {0, 0};
  GLuint atlas_ = 0;
  GLuint copy_fbo_ = 0, copy_rbo_ = 0;
  bool has_copy_ = false;
  int atlas_size_ = 0;
  std::string renderer_;
  static constexpr int kPlainAtlasSize = 4;  // until text asks for the real atlas
  std::vector<Vertex> pending_;
  std::vector<std::uint32_t> pending_index_;
  bool ready_ = false;
};

}  // namespace

std::unique_ptr<Backend> make_backend(int width, int height, int samples) {
  return std::make_unique<OsMesaBackend>(width, height, samples);
}

}  // namespace render
