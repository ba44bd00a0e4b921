# CGAL (the Delaunay triangulation of the velocity space) stays in velocity_space.cpp.
eugene_module(locomotion PUBLIC eugene_kinematics PRIVATE CGAL::CGAL)
