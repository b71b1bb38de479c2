#pragma once
// `sumonav run --mpi` under mpirun: every rank runs its share of the work units (rank R of K
// takes shard R/K) into a run folder of its own, the ranks' results.sqlite files are gathered
// on rank 0 over MPI and merged there into the run folder, byte-identical to a single-process
// run's. Built only with MPI (CMake option SUMONAV_WITH_MPI, docs/cluster.md).

#include <atomic>

#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::cli {

/// Whether this binary was built with MPI.
bool mpi_available() noexcept;

/// Runs the study on every rank and merges on rank 0; the same exit code on every rank
/// (0, 1 when some rank failed, 130 when interrupted). Only rank 0 prints the summary.
/// Throws UsageError when the binary was built without MPI.
int run_study_mpi(const scenarios::Scenario& s, study::StudyOptions o, bool quiet, const std::atomic<bool>& stop);

}  // namespace sumonav::cli
