# Rotorcraft physics and solution procedures. Each folder is a namespace rotorcraft::<folder>.
# Headers are included from the repository root: #include "core/<module>/<file>.hpp".
file(GLOB ROTORCRAFT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(rotorcraft_core STATIC ${ROTORCRAFT_CORE_SOURCES})
add_library(rotorcraft::core ALIAS rotorcraft_core)
target_include_directories(rotorcraft_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorcraft_core
  PUBLIC rotorcraft::base rotorcraft::wake_kernels Eigen3::Eigen TBB::tbb
  PRIVATE rotorcraft_flags)
if(TARGET rotorcraft_isa)
  target_link_libraries(rotorcraft_core PUBLIC rotorcraft_isa)
endif()
