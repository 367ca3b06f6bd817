#!/usr/bin/env bash
# Runs the multi-threaded tests under ThreadSanitizer and fails on any report: runStudy with one
# and two threads, sharded and merged (sim_tests Study.*), the Kinect's rows over 2 to 64 threads
# (sim_tests KinectWorldTest's thread-count tests and the 3-thread lateral-noise frame), and the
# CLI's study, shard and merge round trip (tools_tests
# ValidateCli.StudyShardsMergeIntoTheUnshardedBytes, whose corridor-sim children are instrumented
# too) and a study on two threads whose journal stops taking trials (tools_tests
# WriteFailureCatalogue.AJournalThatFailsUnderTwoThreadsStopsBoth). Preset "tsan", build/tsan; builds only the targets those tests need.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/deps.sh

corridor_install_missing_packages
export CCACHE_BASEDIR="$PWD"
# A report makes the process exit 66, so the test (or the CLI child inside it) fails. Set before
# the build too: listing the tests after linking them runs the instrumented executables.
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 suppressions=$PWD/tools/tsan.supp"
cmake --preset tsan
cmake --build --preset tsan
build/tsan/tests/sim_tests --gtest_filter='Study.*'
build/tsan/tests/sim_tests \
  --gtest_filter='KinectWorldTest.*WhateverTheThreadCount:KinectWorldTest.LateralNoise*'
build/tsan/tests/tools_tests --gtest_filter='ValidateCli.StudyShardsMergeIntoTheUnshardedBytes'
build/tsan/tests/tools_tests \
  --gtest_filter='WriteFailureCatalogue.AJournalThatFailsUnderTwoThreadsStopsBoth'
