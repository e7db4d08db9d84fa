# autorot_app_cli: command-line options (file_error records for bad values), the files a command
# reads and writes (checked before any work), names to paths (cli_find), JSON output, and the
# help, manual page and bash completion from the commands' tables (cli_doc).
add_library(autorot_app_cli STATIC cli.c cli_files.c cli_find.c cli_doc.c output.c)
target_include_directories(autorot_app_cli PUBLIC ${PROJECT_SOURCE_DIR})
# cli_find: the install's share directory relative to the executable's, and the build's own
# trees (the source tree is a data root only for an executable inside this build tree).
file(RELATIVE_PATH autorot_bin_to_data /autorot/${CMAKE_INSTALL_BINDIR}
     /autorot/${CMAKE_INSTALL_DATADIR}/autorot)
target_compile_definitions(autorot_app_cli PRIVATE
  AUTOROT_BIN_TO_DATA="${autorot_bin_to_data}"
  AUTOROT_BUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AUTOROT_BUILD_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(autorot_app_cli PUBLIC autorot_files PkgConfig::JANSSON)
autorot_warnings(autorot_app_cli)
