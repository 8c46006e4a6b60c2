# mend_render: off-screen GL (backend from MEND_GL_BACKEND) and camera rendering.
add_library(mend_render
  camera_renderer.cc
  gl_context.cc
)
target_include_directories(mend_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_render PUBLIC mujoco::mujoco PRIVATE mend_gl_backend)
