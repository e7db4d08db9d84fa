# autorot_app_run: what a flown run shares (sim, replay, fly): the --pilot choice, the optimal
# landing, the telemetry and recording files, the summary's keys.
add_library(autorot_app_run STATIC app_pilot.c run_io.c run_summary.c)
target_include_directories(autorot_app_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_run PUBLIC autorot_app_cli autorot_pilots autorot_optimal
  autorot_world autorot_files autorot_model PkgConfig::JANSSON)
autorot_warnings(autorot_app_run)

# autorot_app_job: the window's background work, one worker thread running jobs one at a time
# (job.h: the ghost's solve, the debrief's re-plan; IPOPT solves one problem at a time).
find_package(Threads REQUIRED)
add_library(autorot_app_job STATIC job.c)
target_include_directories(autorot_app_job PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_job PUBLIC autorot_base Threads::Threads)
autorot_warnings(autorot_app_job)
