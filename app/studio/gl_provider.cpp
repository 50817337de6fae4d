#include "app/studio/gl_provider.h"

#include <dlfcn.h>

#include <GL/gl.h>
#include <GL/osmesa.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <atomic>
#include <string>

#include "render/render_error.h"

// The GL functions forwarded: every one imgui_impl_opengl2.o imports (nm -u), and the
// few the studio and has_render call themselves. X(return, name, parameters, arguments).
#define HAS_FORWARDED_GL(X)                                                                   \
  X(void, glActiveTexture, (GLenum a), (a))                                                    \
  X(void, glBindTexture, (GLenum a, GLuint b), (a, b))                                         \
  X(void, glBlendFunc, (GLenum a, GLenum b), (a, b))                                           \
  X(void, glClear, (GLbitfield a), (a))                                                        \
  X(void, glClearColor, (GLclampf a, GLclampf b, GLclampf c, GLclampf d), (a, b, c, d))        \
  X(void, glColorPointer, (GLint a, GLenum b, GLsizei c, const GLvoid* d), (a, b, c, d))       \
  X(void, glDeleteTextures, (GLsizei a, const GLuint* b), (a, b))                              \
  X(void, glDisable, (GLenum a), (a))                                                          \
  X(void, glDisableClientState, (GLenum a), (a))                                               \
  X(void, glDrawElements, (GLenum a, GLsizei b, GLenum c, const GLvoid* d), (a, b, c, d))      \
  X(void, glEnable, (GLenum a), (a))                                                           \
  X(void, glEnableClientState, (GLenum a), (a))                                                \
  X(void, glFinish, (void), ())                                                                \
  X(void, glGenTextures, (GLsizei a, GLuint* b), (a, b))                                       \
  X(void, glGetIntegerv, (GLenum a, GLint* b), (a, b))                                         \
  X(const GLubyte*, glGetString, (GLenum a), (a))                                              \
  X(void, glGetTexEnviv, (GLenum a, GLenum b, GLint* c), (a, b, c))                            \
  X(void, glLoadIdentity, (void), ())                                                          \
  X(void, glMatrixMode, (GLenum a), (a))                                                       \
  X(void, glOrtho, (GLdouble a, GLdouble b, GLdouble c, GLdouble d, GLdouble e, GLdouble f),   \
    (a, b, c, d, e, f))                                                                        \
  X(void, glPixelStorei, (GLenum a, GLint b), (a, b))                                          \
  X(void, glPolygonMode, (GLenum a, GLenum b), (a, b))                                         \
  X(void, glPopAttrib, (void), ())                                                             \
  X(void, glPopMatrix, (void), ())                                                             \
  X(void, glPushAttrib, (GLbitfield a), (a))                                                   \
  X(void, glPushMatrix, (void), ())                                                            \
  X(void, glReadBuffer, (GLenum a), (a))                                                       \
  X(void, glReadPixels, (GLint a, GLint b, GLsizei c, GLsizei d, GLenum e, GLenum f, GLvoid* g), \
    (a, b, c, d, e, f, g))                                                                     \
  X(void, glScissor, (GLint a, GLint b, GLsizei c, GLsizei d), (a, b, c, d))                   \
  X(void, glShadeModel, (GLenum a), (a))                                                       \
  X(void, glTexCoordPointer, (GLint a, GLenum b, GLsizei c, const GLvoid* d), (a, b, c, d))    \
  X(void, glTexEnvi, (GLenum a, GLenum b, GLint c), (a, b, c))                                 \
  X(void, glTexImage2D,                                                                        \
    (GLenum a, GLint b, GLint c, GLsizei d, GLsizei e, GLint f, GLenum g, GLenum h,            \
     const GLvoid* i),                                                                         \
    (a, b, c, d, e, f, g, h, i))                                                               \
  X(void, glTexParameteri, (GLenum a, GLenum b, GLint c), (a, b, c))                           \
  X(void, glVertexPointer, (GLint a, GLenum b, GLsizei c, const GLvoid* d), (a, b, c, d))      \
  X(void, glViewport, (GLint a, GLint b, GLsizei c, GLsizei d), (a, b, c, d))

namespace {

using has::studio::GlProvider;

// 0: none chosen yet; else 1 + GlProvider.
std::atomic<int> chosen{0};

void* from_provider(const char* name) {
  switch (chosen.load(std::memory_order_acquire)) {
    case 1 + static_cast<int>(GlProvider::kGlfw):
      return reinterpret_cast<void*>(glfwGetProcAddress(name));
    case 1 + static_cast<int>(GlProvider::kOsMesa):
      return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
    default:
      break;
  }
  if (OSMesaGetCurrentContext() != nullptr) return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  return dlsym(RTLD_NEXT, name);
}

// One slot per function: the entry point, resolved on first use (or by use_gl_provider).
// Atomic because has_render may draw on several threads; every thread would resolve the
// same address.
struct Slot {
  std::atomic<void*> entry{nullptr};
  const char* name;
  void* self;  // our own definition: a provider must never hand it back (endless recursion)
};

template <typename Fn>
Fn resolved(Slot& slot) {
  void* p = slot.entry.load(std::memory_order_acquire);
  if (p == nullptr) {
    p = from_provider(slot.name);
    if (p == slot.self) p = nullptr;
    slot.entry.store(p, std::memory_order_release);
  }
  return reinterpret_cast<Fn>(p);
}

#define HAS_SLOT(ret, name, params, args) Slot slot_##name{nullptr, #name, nullptr};
HAS_FORWARDED_GL(HAS_SLOT)
#undef HAS_SLOT

}  // namespace

// The forwarding definitions, with C linkage and the exact prototypes of <GL/gl.h>. A
// function no provider has is a no-op (returning null) rather than a crash: the view
// then stays blank, and use_gl_provider has already reported the missing name.
#define HAS_DEFINE(ret, name, params, args)                                 \
  extern "C" ret GLAPIENTRY name params {                                   \
    using Result = ret;                                                     \
    const auto fn = resolved<ret(GLAPIENTRY*) params>(slot_##name);        \
    if (fn == nullptr) return Result();                                     \
    return fn args;                                                         \
  }
HAS_FORWARDED_GL(HAS_DEFINE)
#undef HAS_DEFINE

namespace has::studio {

void use_gl_provider(GlProvider provider) {
  chosen.store(1 + static_cast<int>(provider), std::memory_order_release);
  std::string missing;
#define HAS_RESOLVE(ret, name, params, args)                                          \
  slot_##name.self = reinterpret_cast<void*>(&::name);                                \
  slot_##name.entry.store(nullptr, std::memory_order_release);                         \
  if (resolved<ret(GLAPIENTRY*) params>(slot_##name) == nullptr)                       \
    missing += std::string(missing.empty() ? "" : ", ") + #name;
  HAS_FORWARDED_GL(HAS_RESOLVE)
#undef HAS_RESOLVE
  if (!missing.empty())
    throw RenderError(std::string("the ") + (provider == GlProvider::kGlfw ? "window's" : "OSMesa") +
                      " OpenGL does not provide " + missing);
}

}  // namespace has::studio
