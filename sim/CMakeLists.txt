# sim/: the physics, the ODE world, optimal control and the files. No SDL, no GL.
add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(files)
add_subdirectory(world)
add_subdirectory(optimal)
