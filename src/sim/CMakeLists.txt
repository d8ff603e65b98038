# sim: the MuJoCo implementation of Body, model templates, offscreen rendering.
# The only module that includes mujoco.h; its public headers do not.
ontogeny_library(ontogeny_sim
  SOURCES
    body_watch.cc
    handeye_platform.cc
    icub_platform.cc
    model_template.cc
    mjcf_compiler.cc
    mujoco_body.cc
    mujoco_errors.cc
    nao_platform.cc
    object_file.cc
    offscreen_renderer.cc
    range_camera.cc
    scaffolding_platform.cc
    scene_view.cc
    scripted_person.cc
    video_recorder.cc
  PUBLIC_LIBS ontogeny_body
  # libEGL is dlopen'ed only when ONTOGENY_GL=egl (see offscreen_renderer.cc): linking it would
  # make MuJoCo's GL loader pick EGL over OSMesa and break the default backend.
  PRIVATE_LIBS ontogeny_core mujoco::mujoco ${OSMESA_LIBRARY} ${CMAKE_DL_LIBS})
target_compile_definitions(ontogeny_sim PRIVATE ONTOGENY_MODELS_DIR="${ONTOGENY_MODELS_DIR}")

# Conformance kit for any MujocoBody (header-only, GoogleTest): sim/testing/conformance.h.
if(ONTOGENY_BUILD_TESTS)
  add_library(ontogeny_sim_testing INTERFACE)
  target_link_libraries(ontogeny_sim_testing INTERFACE ontogeny_sim GTest::gtest)
  add_subdirectory(tests)
endif()
