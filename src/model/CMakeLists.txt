# The model stage runs the network with Eigen (header-only); hot code is compiled for the host.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(l2l_model PRIVATE Eigen3::Eigen)
target_compile_options(l2l_model PRIVATE -O3 -march=native -DEIGEN_NO_DEBUG)
