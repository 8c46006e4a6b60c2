# mend_recovery: failure reason analysis, DECIDER, MOA, PLAN-PATCHER. No MuJoCo, OpenCV or GL.
add_library(mend_recovery INTERFACE)
target_link_libraries(mend_recovery INTERFACE mend_core)
