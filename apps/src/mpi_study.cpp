#include "mpi_study.hpp"

#include <climits>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "cli_study.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/results/results_store.hpp"

#ifdef SUMONAV_HAVE_MPI
#include <mpi.h>
#endif

namespace sumonav::cli {

namespace fs = std::filesystem;

#ifndef SUMONAV_HAVE_MPI

bool mpi_available() noexcept { return false; }

int run_study_mpi(const scenarios::Scenario&, study::StudyOptions, bool, const std::atomic<bool>&) {
  throw UsageError("sumonav run",
                   "--mpi: this sumonav was built without MPI (install libopenmpi-dev and "
                   "configure with -DSUMONAV_WITH_MPI=ON)");
}

#else

bool mpi_available() noexcept { return true; }

namespace {

// MPI_Init / MPI_Finalize around one study.
class MpiSession {
 public:
  MpiSession() {
    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready) MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() {
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

// Status of a rank: 0 finished, 1 failed, 130 interrupted; the worst one wins.
int worst_status(int mine) {
  int worst = 0;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}

std::string rank_folder(const std::string& out, int rank, int size) {
  std::string base = out;
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  return (fs::path(base + ".ranks") / ("rank-" + std::to_string(rank) + "-of-" + std::to_string(size))).string();
}

void print_rank_failure(int rank, const std::string& message) {
  if (!message.empty()) std::cerr << "sumonav run --mpi: rank " << rank << ": " << message << "\n";
}

// This rank's share of the study: 0 finished, 1 failed, 2 bad input, 130 interrupted. A
// failure's message goes to stderr here, since the ranks agree only on the worst status.
int run_share(const scenarios::Scenario& s, const study::StudyOptions& o, bool quiet, const std::atomic<bool>& stop,
              const std::string& ranks_dir, int rank) {
  int status = 0;
  std::string message;
  try {
    std::error_code ec;
    fs::create_directories(ranks_dir, ec);
    if (ec) throw ConfigError(ranks_dir, "cannot create the ranks' folder: " + ec.message());
    // A rank whose folder is complete finished in an earlier session: only its
    // results travel.
    if (!fs::is_regular_file(fs::path(o.out) / "results.sqlite")) {
      const study::StudyOutcome r = run_cli_study(s, o, quiet, stop);
      if (r.interrupted) status = 130;
    }
  } catch (const ConfigError& e) {
    status = 2;
    message = e.what();
  } catch (const DataError& e) {
    status = 2;
    message = e.what();
  } catch (const std::exception& e) {
    status = 1;
    message = e.what();
  }
  print_rank_failure(rank, message);
  return status;
}

// This rank's results.sqlite; nullopt on every rank when some rank cannot read its own or
// send it.
std::optional<std::string> read_rank_store(const std::string& rank_out, const MpiSession& mpi) {
  std::string bytes;
  std::string message;
  int status = 0;
  try {
    bytes = read_file((fs::path(rank_out) / "results.sqlite").string());
  } catch (const std::exception& e) {
    message = e.what();
    status = 1;
  }
  if (worst_status(status) != 0) {
    print_rank_failure(mpi.rank(), message);
    return std::nullopt;
  }
  // MPI counts are ints: a rank's store beyond 2 GiB goes through --shard and merge instead.
  if (bytes.size() > static_cast<std::size_t>(INT_MAX) / static_cast<std::size_t>(mpi.size())) {
    message = "the rank's results.sqlite (" + std::to_string(bytes.size()) +
              " bytes) is too large to gather over MPI; run the ranks with --shard I/N and sumonav merge";
    status = 1;
  }
  if (worst_status(status) != 0) {
    print_rank_failure(mpi.rank(), message);
    return std::nullopt;
  }
  return bytes;
}

// Every rank's store, end to end on rank 0 (empty elsewhere).
struct GatheredStores {
  std::string bytes;
  std::vector<int> sizes;
  std::vector<int> offsets;
};

GatheredStores gather_stores(const std::string& mine, const MpiSession& mpi) {
  GatheredStores g;
  const int size = static_cast<int>(mine.size());
  g.sizes.resize(static_cast<std::size_t>(mpi.size()));
  MPI_Gather(&size, 1, MPI_INT, g.sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  g.offsets.assign(g.sizes.size(), 0);
  if (mpi.rank() == 0) {
    long long total = 0;
    for (std::size_t i = 0; i < g.sizes.size(); ++i) {
      g.offsets[i] = static_cast<int>(total);
      total += g.sizes[i];
    }
    g.bytes.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), size, MPI_BYTE, g.bytes.data(), g.sizes.data(), g.offsets.data(), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  return g;
}

// On rank 0: the gathered stores as files, merged into the run folder by `sumonav merge`;
// its exit code.
int merge_on_rank_0(const GatheredStores& g, const std::string& ranks_dir, const std::string& final_out, bool quiet) {
  try {
    std::vector<std::string> stores;
    for (std::size_t i = 0; i < g.sizes.size(); ++i) {
      const std::string path = (fs::path(ranks_dir) / ("gathered-" + std::to_string(i) + ".sqlite")).string();
      write_file_atomically(path, std::string_view(g.bytes).substr(static_cast<std::size_t>(g.offsets[i]),
                                                                   static_cast<std::size_t>(g.sizes[i])));
      stores.push_back(path);
    }
    std::vector<std::string> merge_args = {"sumonav merge", "--out", final_out};
    if (quiet) merge_args.emplace_back("--quiet");
    for (const std::string& p : stores) merge_args.push_back(p);
    const int status = run_merge(merge_args);
    if (status == 0) fs::remove_all(ranks_dir);
    return status;
  } catch (const std::exception& e) {
    std::cerr << "sumonav run --mpi: merging on rank 0: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int run_study_mpi(const scenarios::Scenario& s, study::StudyOptions o, bool quiet, const std::atomic<bool>& stop) {
  const MpiSession mpi;
  const std::string final_out = o.out;
  const std::string ranks_dir = fs::path(rank_folder(final_out, 0, 1)).parent_path().string();
  o.shard_index = mpi.rank();
  o.shard_count = mpi.size();
  o.out = rank_folder(final_out, mpi.rank(), mpi.size());
  if (mpi.rank() != 0) quiet = true;

  if (const int status = worst_status(run_share(s, o, quiet, stop, ranks_dir, mpi.rank())); status != 0) {
    if (mpi.rank() == 0 && status == 130) {
      std::cerr << "\ninterrupted: every rank keeps its finished work units under " << ranks_dir
                << "\nto resume, run the same mpirun command again with the same "
                   "--out\n";
    }
    return status;
  }
  const std::optional<std::string> bytes = read_rank_store(o.out, mpi);
  if (!bytes) return 1;
  const GatheredStores gathered = gather_stores(*bytes, mpi);
  int status = mpi.rank() == 0 ? merge_on_rank_0(gathered, ranks_dir, final_out, quiet) : 0;
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (status == 0 && mpi.rank() != 0) {
    // Without a shared file system, rank 0 could not remove this node's folder.
    std::error_code ec;
    fs::remove_all(o.out, ec);
  }
  return status;
}

#endif

}  // namespace sumonav::cli
