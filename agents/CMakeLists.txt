# Pure frontseat chain (no middleware): heading/speed PID and the Eq. 10 mixer.
add_library(convoy_frontseat
  frontseat/src/scalar_pid.cpp
  frontseat/src/thrust_mixer.cpp
  frontseat/src/frontseat.cpp)
target_include_directories(convoy_frontseat PUBLIC frontseat/include)
target_link_libraries(convoy_frontseat PUBLIC convoy_common)
convoy_warnings(convoy_frontseat)
