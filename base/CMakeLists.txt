# The base layer shared by wake_kernels/ and core/ (ARCHITECTURE.md, "Layers"): input errors,
# the one door to TBB (parallel loops and the thread-count setting) and quadrature rules.
# Namespace rotorcraft; headers are included as "base/<file>.hpp". It includes nothing of the
# project's other folders.
file(GLOB ROTORCRAFT_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rotorcraft_base STATIC ${ROTORCRAFT_BASE_SOURCES})
add_library(rotorcraft::base ALIAS rotorcraft_base)
target_include_directories(rotorcraft_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorcraft_base PUBLIC TBB::tbb PRIVATE rotorcraft_flags)
if(TARGET rotorcraft_isa)
  target_link_libraries(rotorcraft_base PUBLIC rotorcraft_isa)
endif()
