#pragma once
/// \file track_queue.hpp
/// The work queue of `discern identify`: work(k) for every track k in [0, count), each result a
/// vector of doubles (identify_run.hpp packs a TrackResult into one), collected on rank 0 in
/// track order, so the output does not depend on how the work was spread.
///
/// In one process the tracks go to `threads` threads taking the next index from a shared
/// counter. Under mpirun (built with MPI, DISCERN_MPI; the launcher's environment variables
/// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK start MPI) rank 0 keeps the counter: its own
/// threads take tracks from it, and its main thread serves the other ranks, which ask for
/// `threads` tracks at a time, identify them on their threads and send the results back
/// (dynamic load balance: tracks differ in length). Only the track index goes to a worker
/// (every rank reads the data and the models itself: a shared or copied folder), and only the
/// packed result comes back: about 6 doubles per model step and 12 per lane change.
///
/// \code
///   MpiRanks mpi;                        // MPI_Init when launched by mpirun
///   std::vector<std::vector<double>> out;  // filled on rank 0 only
///   runTrackQueue(mpi, tracks.size(), threads, [&](std::size_t k) { return pack(identify(k)); }, out);
///   if (mpi.rank() == 0) write(out);
/// \endcode
#include <cstddef>
#include <functional>
#include <vector>

namespace discern::apps::identify {

/// MPI for the lifetime of the object when the process runs under mpirun and discern was built
/// with MPI; otherwise one rank (rank 0 of 1).
class MpiRanks {
 public:
  MpiRanks();
  int rank() const { return rank_; }
  int size() const { return size_; }
  ~MpiRanks();  // MPI_Finalize when MPI_Init was called
  MpiRanks(const MpiRanks&) = delete;  // one per process
  MpiRanks& operator=(const MpiRanks&) = delete;
  bool active() const { return active_; }
  /// True when discern was built with MPI.
  static bool available();

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

using TrackWork = std::function<std::vector<double>(std::size_t)>;

/// Runs `work` for every index; `results` (resized to `count`) holds them on rank 0 (empty on
/// the other ranks). An exception in a work item is rethrown on its rank.
void runTrackQueue(const MpiRanks& mpi, std::size_t count, int threads, const TrackWork& work,
                   std::vector<std::vector<double>>& results);

}  // namespace discern::apps::identify
