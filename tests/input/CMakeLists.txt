# Input tests without a device: the mapping file, the axis curves, the controls' pick-up and the
# human pilot (the window's real input path, under Xvfb with SDL's virtual joystick, is
# tests/fly).
autorot_test(test_input SOURCES test_input.c LIBS autorot_pilots)

# The optimal pilot's law on a made-up ghost (its end-to-end landings are tests/app and replay).
autorot_test(test_pilot_optimal SOURCES test_pilot_optimal.c LIBS autorot_pilots)
