#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: a Debug build (Eigen's and mcid's assertions on) at
# -O1 in build-sanitize/, then the default tests under it. The `install` test is left out: it
# builds a downstream project against the installed libraries, which would need the sanitizer
# runtime linked into that project too, and it checks packaging, not memory.
# Every sanitizer report is an error (halt_on_error, -fno-sanitize-recover).
set -euo pipefail
dir=build-sanitize
extra=()
if command -v ccache >/dev/null; then extra+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# -Wno-maybe-uninitialized: under -fsanitize at -O1 GCC 12 reports false positives inside
# libstdc++ (std::regex's std::function state, seen in tests/model/mujoco_oracle.cpp); the
# Release -Werror stage keeps the warning.
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g -Wno-maybe-uninitialized" \
      -DMCID_SANITIZE=address,undefined -DMCID_WERROR=ON -DMCID_BUILD_BENCHMARKS=OFF \
      "${extra[@]}" >/dev/null
cmake --build "$dir" -j"$MCID_JOBS"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/ci/lsan.supp"
ctest --test-dir "$dir" -LE 'slow|install' --output-on-failure -j"$MCID_JOBS" --timeout 3000
