// Which OpenGL implementation the studio's own GL calls (and those of Dear ImGui's
// OpenGL2 back-end) reach: the window's (GLX, through GLFW) or OSMesa's (headless).
//
// Why this exists: hybrid-studio has both libGL (GLVND; pulled in by libmgl, the plot
// library, and needed by the window) and libOSMesa (the headless renderer) in its
// process, and both export the whole GL API under the same names. A plain call such as
// glDrawElements binds to whichever library the dynamic linker meets first, so one of
// the two modes would draw nothing: measured, with libGL first the OSMesa context
// answers glGetString(GL_RENDERER) with NULL, and with libOSMesa first the window
// works only because Mesa's GLX and OSMesa happen to share libglapi (it would not with
// another vendor's GLX, e.g. NVIDIA's). MuJoCo is not affected: it loads its GL
// functions itself, from the provider whose context is current.
//
// So gl_provider.cpp defines, in the executable, the few GL functions the studio and
// ImGui's OpenGL2 back-end call; each forwards to the entry point of the provider chosen
// at startup (glfwGetProcAddress or OSMesaGetProcAddress). Definitions in the
// executable take precedence over both shared libraries, so the choice does not depend
// on link order. Before a provider is chosen (the `record` and `screenshot` commands,
// which render through OSMesa) a call resolves to OSMesa when an OSMesa context is
// current, else to the next library in the lookup order (what it would have reached
// without this file).
#pragma once

namespace has::studio {

enum class GlProvider {
  kGlfw,    // the GLFW window's context (GLX on X11)
  kOsMesa,  // an OSMesa context (render/offscreen_context.h)
};

// Resolves every forwarded function from `provider`, whose context must be current.
// Throws RenderError naming a function the provider does not have.
void use_gl_provider(GlProvider provider);

}  // namespace has::studio
