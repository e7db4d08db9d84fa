# The sweep (app/sweep, autorot sweep). test_sweep_plan needs no successful H-V solve (about
# 5 s in release: the far-27.87 rule's trims, the bad plans, the merge of synthetic outputs,
# two conditions that fail at once in the local pool, --emit-only) and runs under ASan too.
autorot_test(test_sweep_plan SOURCES test_sweep_plan.c LIBS autorot_app_sweep PkgConfig::JANSSON
  TIMEOUT 300)
set_property(TEST test_sweep_plan APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_sweep_plan autorot)

# Real families of quick.json, locally (kill -9 and resume; one condition against autorot hv)
# and on a real single-node Slurm that the test starts and stops (tests/sweep/slurm-cluster;
# root and Debian's slurmctld, slurmd, slurm-client and munge: scripts/setup-debian): 11
# diagrams of about 3.5 s of processor time each, and Slurm's second-long scheduling cycles:
# 86-232 s in release on the 2 cores while others loaded them (load average 4-12; about 40 s
# expected on a quiet machine). Label "heavy": scripts/test's
# ASan+UBSan stage leaves it to the release build; the same code's cheap paths (the pool, the
# merge, the Slurm scripts) run under ASan in test_sweep_plan.
autorot_test(test_sweep_exec SOURCES test_sweep_exec.c LIBS PkgConfig::JANSSON TIMEOUT 600)
set_property(TEST test_sweep_exec APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
set_property(TEST test_sweep_exec APPEND PROPERTY LABELS heavy slurm)
add_dependencies(test_sweep_exec autorot)
