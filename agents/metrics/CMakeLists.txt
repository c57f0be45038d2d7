# Convoy metrics (paper Eq. 5, Eq. 6, PTIC): owned by the metrics work.
# Pure: range is measured along the leader's recorded trail (trail_projection.h).
add_library(convoy_metrics src/trail_projection.cpp src/convoy_metrics.cpp)
target_include_directories(convoy_metrics PUBLIC include)
target_link_libraries(convoy_metrics PUBLIC convoy_common)
convoy_warnings(convoy_metrics)
