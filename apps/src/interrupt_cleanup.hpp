#pragma once
// Ctrl-C, SIGTERM and SIGHUP for the commands that write output: the unfinished outputs the
// library registered (pending_outputs.hpp: staging folders, temp files, SUMO's logs) are
// removed, a line says so, and the process exits 128 + the signal (130, 143, 129). `run`
// replaces these handlers with its own for the study (it stops and keeps its work for the
// resume) and restores them after.

namespace sumonav::cli {

/// Installs the handlers and the thread that acts on them, for the rest of the process.
/// Signals arriving before are handled by the defaults.
void install_interrupt_cleanup();

/// For the commands that embed SUMO (truth, record, sensors): libsumo aborts its host on some
/// inputs (a failed assertion, SIGABRT). While SUMO is loaded, an abort removes the unfinished
/// outputs and exits 2 with a line saying SUMO aborted (its own message is printed just
/// before); an abort elsewhere removes them too and then aborts as it would have.
void install_sumo_abort_cleanup();

}  // namespace sumonav::cli
