# autorot_render: the 3D scene (GL through a run-time loader), the HUD (cairo), the OSMesa and
# SDL backends, PNG output and the threaded frame writer.
find_package(Threads REQUIRED)

add_library(autorot_render STATIC
  render.c
  camera.c
  scene.c
  mesh.c
  heli_mesh.c
  world_mesh.c
  hud.c
  gl_loader.c
  backend.c
  backend_osmesa.c
  backend_sdl.c
  png_io.c
  frame_writer.c
  synthetic.c
)
target_include_directories(autorot_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_render
  PUBLIC autorot_model autorot_files
  PRIVATE PkgConfig::OSMESA PkgConfig::CAIRO PkgConfig::PNG PkgConfig::DEFLATE PkgConfig::ISAL PkgConfig::SDL2
          Threads::Threads
          ${MATH_LIB})
autorot_warnings(autorot_render)

add_subdirectory(plot)
