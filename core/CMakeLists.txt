add_library(uavtb_core
  src/atomic_file.cc
  src/frames.cc
  src/log.cc
  src/rng.cc
  src/sha256.cc
  src/status.cc)
target_include_directories(uavtb_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtb_core PUBLIC Eigen3::Eigen PRIVATE uavtb_warnings)
