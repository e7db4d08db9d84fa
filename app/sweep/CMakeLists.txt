# autorot_app_sweep: one H-V condition as `autorot hv` computes it (hv_condition, which
# cmd_hv.c uses too), the sweep plan file, the manifest and its conditions (the far-27.87 rule
# from the model's trim), the executors (a local pool of worker processes; a Slurm job array),
# the merge into the family and its figures, and the progress display.
add_library(autorot_app_sweep STATIC hv_condition.c sweep_plan.c sweep_manifest.c sweep_local.c
  sweep_slurm.c sweep_merge.c sweep_progress.c)
target_include_directories(autorot_app_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_sweep PUBLIC autorot_app_cli autorot_plot autorot_optimal
  autorot_files autorot_model autorot_base PkgConfig::JANSSON)
autorot_warnings(autorot_app_sweep)
