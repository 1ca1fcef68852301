# Voronoi (Delaunay) neighbourhoods with CGAL, in a target of their own:
# CGAL adds -frounding-math to whatever links it.
modescope_add_library(modescope_voronoi voronoi.cpp)
target_link_libraries(modescope_voronoi PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
