# autorot_app_cli: command-line options (file_error records for bad values), the files a command
# reads and writes (checked before any work) and JSON output.
add_library(autorot_app_cli STATIC cli.c cli_files.c output.c)
target_include_directories(autorot_app_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_cli PUBLIC autorot_files PkgConfig::JANSSON)
autorot_warnings(autorot_app_cli)
