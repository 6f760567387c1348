#include "apps/identify/track_queue.hpp"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <thread>

#include "core/parallel.hpp"

#ifdef DISCERN_HAVE_MPI
// The C API only: mpi.h would otherwise pull in the deprecated C++ bindings (libmpi_cxx).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace discern::apps::identify {
namespace {

/// Local threads taking indices from `next` until `count`.
void runLocal(std::atomic<std::size_t>& next, std::size_t count, int threads, const TrackWork& work,
              std::vector<std::vector<double>>& results) {
  const int n = std::max(1, core::resolveThreads(threads));
  core::parallelForEach(n, n, [&](int) {
    for (std::size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) results[k] = work(k);
  });
}

}  // namespace

#ifdef DISCERN_HAVE_MPI

namespace {

enum Tag : int { kRequest = 1, kIndices = 2, kResult = 3 };

bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

/// Rank 0's main thread: hands out indices on request and stores the results, until every other
/// rank has been told that the queue is empty.
void serve(int size, std::atomic<std::size_t>& next, std::size_t count, std::vector<std::vector<double>>& results) {
  int running = size - 1;
  while (running > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {  // a blocking probe would spin a core that rank 0's threads use
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    if (st.MPI_TAG == kRequest) {
      int wanted = 0;
      MPI_Recv(&wanted, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::vector<long> indices;
      for (int i = 0; i < wanted; ++i) {
        const std::size_t k = next.fetch_add(1);
        if (k >= count) break;
        indices.push_back(static_cast<long>(k));
      }
      if (indices.empty()) --running;  // an empty answer tells the rank to stop
      MPI_Send(indices.data(), static_cast<int>(indices.size()), MPI_LONG, st.MPI_SOURCE, kIndices, MPI_COMM_WORLD);
    } else {
      int n = 0;
      MPI_Get_count(&st, MPI_DOUBLE, &n);
      std::vector<double> buf(static_cast<std::size_t>(n));
      MPI_Recv(buf.data(), n, MPI_DOUBLE, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      results[static_cast<std::size_t>(buf.at(0))].assign(buf.begin() + 1, buf.end());  // [k, result...]
    }
  }
}

/// A rank > 0: asks for `threads` indices at a time, identifies them, sends the results back.
void workFor(int threads, const TrackWork& work) {
  const int n = std::max(1, core::resolveThreads(threads));
  for (;;) {
    MPI_Send(&n, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
    MPI_Status st;
    MPI_Probe(0, kIndices, MPI_COMM_WORLD, &st);
    int got = 0;
    MPI_Get_count(&st, MPI_LONG, &got);
    std::vector<long> indices(static_cast<std::size_t>(got));
    MPI_Recv(indices.data(), got, MPI_LONG, 0, kIndices, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (indices.empty()) return;
    std::vector<std::vector<double>> out(indices.size());
    core::parallelForEach(static_cast<int>(indices.size()), n, [&](int i) {
      out[static_cast<std::size_t>(i)] = work(static_cast<std::size_t>(indices[static_cast<std::size_t>(i)]));
    });
    for (std::size_t i = 0; i < indices.size(); ++i) {
      std::vector<double> buf{static_cast<double>(indices[i])};
      buf.insert(buf.end(), out[i].begin(), out[i].end());
      MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, kResult, MPI_COMM_WORLD);
    }
  }
}

}  // namespace

MpiRanks::MpiRanks() {
  if (!launchedByMpirun()) return;
  int provided = 0;
  // Only the main thread calls MPI (the identification threads never do).
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
}

MpiRanks::~MpiRanks() {
  if (active_) MPI_Finalize();
}

bool MpiRanks::available() { return true; }

void runTrackQueue(const MpiRanks& mpi, std::size_t count, int threads, const TrackWork& work,
                   std::vector<std::vector<double>>& results) {
  std::atomic<std::size_t> next{0};
  if (mpi.size() <= 1) {
    results.assign(count, {});
    runLocal(next, count, threads, work, results);
    return;
  }
  if (mpi.rank() != 0) {
    results.clear();
    workFor(threads, work);
    return;
  }
  results.assign(count, {});
  std::exception_ptr failure;
  std::thread local([&] {
    try {
      runLocal(next, count, threads, work, results);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  serve(mpi.size(), next, count, results);
  local.join();
  if (failure) std::rethrow_exception(failure);
}

#else  // built without MPI: one process

MpiRanks::MpiRanks() = default;
MpiRanks::~MpiRanks() = default;
bool MpiRanks::available() { return false; }

void runTrackQueue(const MpiRanks&, std::size_t count, int threads, const TrackWork& work,
                   std::vector<std::vector<double>>& results) {
  std::atomic<std::size_t> next{0};
  results.assign(count, {});
  runLocal(next, count, threads, work, results);
}

#endif

}  // namespace discern::apps::identify
