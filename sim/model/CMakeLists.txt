# autorot_model: the pure physics (docs/model.md). No ODE, no I/O.
add_library(autorot_model STATIC
  heli.c
  atmos.c
  model.c
  kernel_real.c
  kernel_cplx.c
  trim.c
  integrate.c
  curves.c
  drivetrain.c
)
target_include_directories(autorot_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_model PUBLIC autorot_base ${MATH_LIB})
autorot_warnings(autorot_model)
# Complex step needs only the textbook complex product and quotient (no inf/NaN recovery):
# exact for the finite values it sees, and several times faster than __muldc3/__divdc3.
set_source_files_properties(kernel_cplx.c PROPERTIES COMPILE_OPTIONS -fcx-limited-range)
