# autorot_plot: report-quality figures (chart layer + the paper's figures) with cairo, PNG and
# SVG. Depends on cairo and the header-only sim/model/units.h and vortex_ring.h (plain-array
# inputs).
add_library(autorot_plot STATIC
  plot_error.c
  plot_style.c
  plot_ticks.c
  plot_figure.c
  plot_text.c
  plot_layout.c
  plot_render.c
  plot_table.c
  plot_output.c
  figures_common.c
  figures_hv.c
  figures_time.c
  figures_vrs.c
  figures_path.c
  figures_model.c
  figures_flare.c
)
target_include_directories(autorot_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_plot PUBLIC autorot_files PkgConfig::CAIRO ${MATH_LIB})
autorot_warnings(autorot_plot)

# The demo: every figure from synthetic data, for reviewers (not installed).
add_executable(plot_demo plot_demo.c)
target_link_libraries(plot_demo PRIVATE autorot_plot)
autorot_warnings(plot_demo)
