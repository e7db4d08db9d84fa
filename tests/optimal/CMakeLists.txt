autorot_test(test_node SOURCES test_node.c LIBS autorot_optimal)
autorot_test(test_toy SOURCES test_toy.c LIBS autorot_optimal)
autorot_test(test_optimal SOURCES test_optimal.c LIBS autorot_optimal autorot_pilots TIMEOUT 600)
autorot_test(test_replan SOURCES test_replan.c LIBS autorot_optimal autorot_pilots TIMEOUT 300)
