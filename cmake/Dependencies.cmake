# Every dependency comes from a Debian 12 package; tools/setup.sh installs them.
# A missing one stops configuration with the package to install.

macro(mend_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "mend: ${what} not found. Install the Debian package '${package}' "
                        "(or run tools/setup.sh, which installs everything).")
  endif()
endmacro()

find_package(Threads REQUIRED)

find_package(mujoco CONFIG QUIET)
mend_require(mujoco_FOUND "MuJoCo (CMake config)" "libmujoco-dev libgl-dev libopengl-dev libegl-dev")
# platform.md pitfall 1: the imported target names /usr/include/libqhull_r/, which only
# libqhull-dev provides; drop include directories that do not exist.
get_target_property(_mend_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_mend_mj_inc)
  set(_mend_mj_inc_kept "")
  foreach(_dir IN LISTS _mend_mj_inc)
    if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
      list(APPEND _mend_mj_inc_kept "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mend_mj_inc_kept}")
endif()

find_package(Eigen3 3.3 CONFIG QUIET)
mend_require(Eigen3_FOUND "Eigen3" "libeigen3-dev")

find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs calib3d videoio)
mend_require(OpenCV_FOUND "OpenCV" "libopencv-dev")

find_package(CLI11 CONFIG QUIET)
mend_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(nlohmann_json 3 CONFIG QUIET)
mend_require(nlohmann_json_FOUND "nlohmann-json" "nlohmann-json3-dev")

find_package(tomlplusplus QUIET)
mend_require(tomlplusplus_FOUND "toml++" "libtomlplusplus-dev")

find_package(PkgConfig QUIET)
mend_require(PkgConfig_FOUND "pkg-config" "pkg-config")
string(TOUPPER "${MEND_GL_BACKEND}" MEND_GL_BACKEND)
if(MEND_GL_BACKEND STREQUAL "OSMESA")
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  mend_require(OSMESA_FOUND "OSMesa (pkg-config osmesa)" "libosmesa6-dev")
  add_library(mend_gl_backend INTERFACE)
  target_link_libraries(mend_gl_backend INTERFACE PkgConfig::OSMESA)
  target_compile_definitions(mend_gl_backend INTERFACE MEND_GL_OSMESA=1)
elseif(MEND_GL_BACKEND STREQUAL "EGL")
  find_package(OpenGL QUIET COMPONENTS EGL)
  mend_require(OpenGL_EGL_FOUND "EGL" "libegl-dev")
  add_library(mend_gl_backend INTERFACE)
  target_link_libraries(mend_gl_backend INTERFACE OpenGL::EGL)
  target_compile_definitions(mend_gl_backend INTERFACE MEND_GL_EGL=1)
else()
  message(FATAL_ERROR "mend: MEND_GL_BACKEND must be OSMESA or EGL, not '${MEND_GL_BACKEND}'")
endif()

if(MEND_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  mend_require(GTest_FOUND "GoogleTest" "libgtest-dev libgmock-dev")
  include(GoogleTest)
endif()
if(MEND_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  mend_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()
