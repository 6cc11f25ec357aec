# Pure mathematics of vortex elements on structure-of-arrays views (ARCHITECTURE.md).
# Headers are included from the repository root: #include "wake_kernels/<file>.hpp".
file(GLOB ROTORCRAFT_WAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rotorcraft_wake_kernels STATIC ${ROTORCRAFT_WAKE_SOURCES})
add_library(rotorcraft::wake_kernels ALIAS rotorcraft_wake_kernels)
target_include_directories(rotorcraft_wake_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorcraft_wake_kernels PUBLIC rotorcraft::base Eigen3::Eigen TBB::tbb PRIVATE rotorcraft_flags)
# Embree 3 (proximity.cpp only: its headers stay inside this folder, behind SegmentBvh).
target_link_libraries(rotorcraft_wake_kernels PRIVATE embree)
if(TARGET rotorcraft_isa)
  target_link_libraries(rotorcraft_wake_kernels PUBLIC rotorcraft_isa)
endif()
