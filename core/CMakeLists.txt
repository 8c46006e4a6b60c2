# mend_core: MEND's kernel. Links no MuJoCo, OpenCV or GL (design.md, section 1).
add_library(mend_core
  operative/completion.cc
)
target_include_directories(mend_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(mend_core PUBLIC cxx_std_20)
