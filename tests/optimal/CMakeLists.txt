autorot_test(test_node SOURCES test_node.c LIBS autorot_optimal)
autorot_test(test_toy SOURCES test_toy.c LIBS autorot_optimal)
# The H-V diagrams (two whole sweeps, about 60 % of the file's time) in an entry of their own
# that runs beside the rest: under ASan on a loaded machine the whole file came near 600 s.
autorot_test(test_optimal SOURCES test_optimal.c LIBS autorot_optimal autorot_pilots TIMEOUT 600
  ARGS -hv_key_points_and_climb)
autorot_test_entry(test_optimal_hv test_optimal TIMEOUT 600 ARGS hv_key_points_and_climb)
# Label "heavy": scripts/test's ASan+UBSan stage leaves it to the release build (146 s there,
# its code, hv.c's sweep, also runs under ASan in test_optimal's hv_point_mass_simple_converges).
set_property(TEST test_optimal_hv APPEND PROPERTY LABELS heavy)
autorot_test(test_replan SOURCES test_replan.c LIBS autorot_optimal autorot_pilots TIMEOUT 300)
autorot_test(test_gauge SOURCES test_gauge.c LIBS autorot_optimal autorot_pilots TIMEOUT 300)
# The light trainer's checks (trims, the rotor's decay, the H-V key points bracketed: seconds),
# and its whole H-V diagram in an entry of its own, heavy (hv.c's sweep also runs under ASan in
# test_optimal's hv_point_mass_simple_converges).
autorot_test(test_trainer SOURCES test_trainer.c LIBS autorot_optimal autorot_pilots TIMEOUT 300
  ARGS -hv_diagram)
autorot_test_entry(test_trainer_hv test_trainer TIMEOUT 300 ARGS hv_diagram)
set_property(TEST test_trainer_hv APPEND PROPERTY LABELS heavy)
