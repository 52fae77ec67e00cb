#pragma once
// The controls of the tests' OpenXR runtime (test_runtime.cpp), reached through dlopen/dlsym:
// what it offers, its frame period, and what it saw of the application's session with graphics.

extern "C" {

// what the runtime saw since the last teletwin_xr_test_offer
struct TeletwinXrTestStats {
  int requirements_calls;    // xrGetOpenGLGraphicsRequirementsKHR
  int gl_sessions;           // sessions created with a valid XrGraphicsBindingOpenGLXlibKHR
  int frames;                // xrEndFrame calls accepted
  int layers;                // projection layers submitted (two views each, images released)
  int swapchains_live;       // swapchains created and not destroyed
  int exit_requests;         // xrRequestExitSession
  int ended_at_stopping;     // xrEndSession after the runtime's STOPPING
  int sessions_destroyed;
  int errors;                // calls a real runtime refuses (wrong order, missing binding, no context)
  unsigned char pixel[4];    // the centre pixel of the last image released (RGBA8)
  char first_error[240];     // the first refused call and why
};

// headless: offer XR_MND_headless; opengl: offer XR_KHR_opengl_enable; resets the stats
typedef void (*TeletwinXrTestOffer)(int headless, int opengl);
// xrWaitFrame returns at the next multiple of period_s (default 1/90 s)
typedef void (*TeletwinXrTestSetFramePeriod)(double period_s);
typedef void (*TeletwinXrTestGetStats)(TeletwinXrTestStats* out);
// ignore != 0: xrRequestExitSession succeeds but the runtime never says STOPPING (a hung runtime)
typedef void (*TeletwinXrTestIgnoreExit)(int ignore);

}  // extern "C"
