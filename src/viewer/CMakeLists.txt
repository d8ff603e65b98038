# viewer: `ontogeny view`, an experiment or a model live in a window (GLFW, painted with Xlib).
# Without GLFW (or X11) the module builds a stub that says so.
find_package(glfw3 3.3 QUIET)
find_package(X11 QUIET)
if(glfw3_FOUND AND X11_FOUND)
  ontogeny_library(ontogeny_viewer
    SOURCES viewer.cc window.cc
    PRIVATE_LIBS ontogeny_experiments ontogeny_sim ontogeny_perception ontogeny_core glfw
                 X11::X11)
  set(ONTOGENY_HAVE_VIEWER ON)
else()
  message(STATUS "GLFW or X11 not found: ontogeny view is built without a window")
  ontogeny_library(ontogeny_viewer SOURCES stub.cc)
  set(ONTOGENY_HAVE_VIEWER OFF)
endif()

if(ONTOGENY_BUILD_TESTS)
  add_subdirectory(tests)
endif()
