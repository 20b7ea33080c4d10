// The offscreen context the render tests share (made once, kept to the end of the process), and
// the skip used where no context can be made at all.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render/gl_context.h"

namespace dtf::render::test {

// Returns the shared context made current, or null (with `why` set) when none can be made.
inline GlContext* sharedContext(std::string* why) {
  static std::string error;
  static GlContext* context = [] {
    try {
      return createOffscreenContext().release();  // kept: drivers dislike teardown at exit
    } catch (const GlUnavailable& e) {
      error = e.what();
      return static_cast<GlContext*>(nullptr);
    }
  }();
  if (context) context->makeCurrent();
  if (why) *why = error;
  return context;
}

}  // namespace dtf::render::test

// Skips the test (ctest reports SKIPPED) only when neither EGL nor OSMesa gives a context.
#define DTF_REQUIRE_GL()                                                                   \
  do {                                                                                     \
    std::string why;                                                                       \
    if (!::dtf::render::test::sharedContext(&why))                                         \
      GTEST_SKIP() << "no OpenGL context can be made on this machine: " << why;            \
  } while (0)
