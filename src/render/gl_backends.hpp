#pragma once
// The two implementations of GlContext (gl_context.hpp), for gl_context.cpp.
#include <memory>
#include <string>

#include "rmpcatch/render/gl_context.hpp"

namespace rmpcatch::render::detail {

/// An OSMesa context, current on this thread (osmesa_context.cpp); RenderError on failure.
std::unique_ptr<GlContext> makeOsmesaContext();
/// An EGL context, current on this thread, or null with the reason in *why_not
/// (egl/egl_context.cpp; egl/no_egl.cpp in a build without EGL). The first one
/// made makes libEGL global, so that MuJoCo loads its GL entry points from it.
std::unique_ptr<GlContext> makeEglContext(std::string* why_not);
/// Whether makeEglContext could succeed (nothing made current, nothing made global).
bool probeEgl(std::string* why_not);
bool eglBuiltIn();

}  // namespace rmpcatch::render::detail
