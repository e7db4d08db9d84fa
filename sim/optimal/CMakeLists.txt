# autorot_optimal: direct collocation of the landing and H-V problems, solved with IPOPT.
add_library(autorot_optimal STATIC
  node.c
  collocation.c
  trajectory.c
  ocp.c
  ocp_rows.c
  landing.c
  scenario_optimal.c
  verify.c
  hv.c
  parallel.c
  psd.c
  replan.c
  planner.c
)
target_include_directories(autorot_optimal PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(autorot_optimal PUBLIC autorot_world autorot_files autorot_model PkgConfig::IPOPT
                      PkgConfig::LAPACK
                      Threads::Threads)
autorot_warnings(autorot_optimal)
