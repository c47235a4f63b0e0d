# geometry: sonar circle fitting (Eigen, CGAL segmentation), OctoMap world model, OMPL roadmap,
# visibility. Plain geometry in and out; knows nothing of kb/ or pddl/. Each heavy library
# (CGAL, Eigen's solvers, OctoMap, OMPL) is confined to one translation unit.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)

# CGAL's flags (-frounding-math) stay on its one translation unit.
add_library(ontoplan_geometry_cgal OBJECT src/slice_segmentation.cpp)
target_include_directories(ontoplan_geometry_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ontoplan_geometry_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
set_target_properties(ontoplan_geometry_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ontoplan_geometry
  src/circle_fit.cpp
  src/arc_coverage.cpp
  src/outline_checks.cpp
  src/circle_merger.cpp
  src/world_model.cpp
  src/voxel_index.cpp
  src/segment_buckets.cpp
  src/roadmap.cpp
  src/visibility.cpp
  $<TARGET_OBJECTS:ontoplan_geometry_cgal>
)
ontoplan_library(ontoplan_geometry geometry PC_REQUIRES eigen3 octomap ompl PC_LIBS -lgmp -lmpfr)
target_include_directories(ontoplan_geometry SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(ontoplan_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE ${OCTOMAP_LIBRARIES} ${OMPL_LIBRARIES} gmp mpfr)  # gmp, mpfr: CGAL's exact fallback
