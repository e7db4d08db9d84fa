# Input tests without a device: the mapping file, the axis curves, the controls' pick-up and the
# human pilot (the window's real input path, under Xvfb with SDL's virtual joystick, is
# tests/fly).
autorot_test(test_input SOURCES test_input.c LIBS autorot_pilots autorot_input_sdl)

# The optimal pilot's law on a made-up ghost (its end-to-end landings are tests/app and replay).
autorot_test(test_pilot_optimal SOURCES test_pilot_optimal.c LIBS autorot_pilots autorot_input_sdl)

# The live optimal pilot (re-planning, deterministic) at the knee: safe, 3 points of rotor margin,
# twice the same (two flights of 5.5 s, about 40 re-plans each; measured at load average 10-13 on
# the 2 cores: 49 s RelWithDebInfo, 165 s ASan, about 35 s of processor time there).
autorot_test(test_pilot_optimal_live SOURCES test_pilot_optimal_live.c LIBS autorot_pilots
  TIMEOUT 600)

# The throttle and the power recovery: the drivetrain's spool-up and needles, and a straight-in
# autorotation from 400 ft ending in a hover (about 30 s of flight, a second or two).
autorot_test(test_power_recovery SOURCES test_power_recovery.c LIBS autorot_pilots)

# The live optimal pilot on the light trainer's shipped failures outside its unsafe region: the
# two nearest its edge here (seconds), the four long glides in an entry of their own, heavy (the
# live pilot's code runs under ASan here and in test_pilot_optimal_live).
autorot_test(test_pilot_optimal_r22 SOURCES test_pilot_optimal_r22.c LIBS autorot_pilots
  TIMEOUT 600 ARGS hover_300ft level_40kt_100ft)
autorot_test_entry(test_pilot_optimal_r22_glides test_pilot_optimal_r22 TIMEOUT 600
  ARGS -hover_300ft -level_40kt_100ft)
set_property(TEST test_pilot_optimal_r22_glides APPEND PROPERTY LABELS heavy)
