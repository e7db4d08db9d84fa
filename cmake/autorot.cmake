# Shared compile settings for every autorot target.

# Determinism: no fused multiply-add contraction, so that the same inputs give
# bit-identical results whatever the optimisation level or sanitizer build.
add_compile_options(-ffp-contract=off -fno-fast-math)

# AUTOROT_SANITIZE: ON (or address) for AddressSanitizer and UndefinedBehaviorSanitizer,
# thread for ThreadSanitizer (scripts/test builds the threaded tests with it; the two cannot
# be combined in one build).
if(AUTOROT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(AUTOROT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Per-target warnings (not global, so that third-party code is never affected).
function(autorot_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wstrict-prototypes -Wmissing-prototypes)
  if(AUTOROT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
