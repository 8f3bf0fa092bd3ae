#include "parallel/mpi_context.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#ifdef DAMSPH_HAVE_MPI
#include <mpi.h>
#endif

namespace damsph {

bool MpiContext::built_with_mpi() {
#ifdef DAMSPH_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool MpiContext::launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef DAMSPH_HAVE_MPI
namespace {

void check(int rc, const char* call) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(fmt::format("{} failed: {}", call, std::string(text, static_cast<std::size_t>(length))));
}

// The largest piece of one message of gather and broadcast: well under
// MPI's int count of bytes.
constexpr std::size_t kPiece = std::size_t{1} << 30;

int as_count(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error(fmt::format("{}: {} bytes in one message, more than MPI's int count allows", what, n));
  return static_cast<int>(n);
}

}  // namespace
#endif

MpiContext::MpiContext(int* argc, char*** argv) {
#ifdef DAMSPH_HAVE_MPI
  if (!launched()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  }
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
#else
  (void)argc;
  (void)argv;
#endif
}

MpiContext::~MpiContext() {
#ifdef DAMSPH_HAVE_MPI
  if (!active_) return;
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
#endif
}

double MpiContext::min(double x) const {
#ifdef DAMSPH_HAVE_MPI
  if (active_) {
    double out = x;
    check(MPI_Allreduce(&x, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce (min)");
    return out;
  }
#endif
  return x;
}

std::int64_t MpiContext::sum(std::int64_t x) const { return sum(std::vector<std::int64_t>{x})[0]; }

std::vector<std::int64_t> MpiContext::sum(const std::vector<std::int64_t>& x) const {
#ifdef DAMSPH_HAVE_MPI
  if (active_) {
    std::vector<std::int64_t> out(x.size());
    check(MPI_Allreduce(x.data(), out.data(), as_count(x.size(), "sum"), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD),
          "MPI_Allreduce (sum)");
    return out;
  }
#endif
  return x;
}

std::vector<std::int64_t> MpiContext::all_gather(std::int64_t x) const {
  std::vector<std::int64_t> out(static_cast<std::size_t>(size_), x);
#ifdef DAMSPH_HAVE_MPI
  if (active_)
    check(MPI_Allgather(&x, 1, MPI_INT64_T, out.data(), 1, MPI_INT64_T, MPI_COMM_WORLD), "MPI_Allgather");
#endif
  return out;
}

std::vector<std::vector<std::byte>> MpiContext::exchange(const std::vector<std::vector<std::byte>>& send) const {
  if (send.size() != static_cast<std::size_t>(size_))
    throw std::invalid_argument(fmt::format("exchange: {} send buffers for {} ranks", send.size(), size_));
#ifdef DAMSPH_HAVE_MPI
  if (active_) {
    // A sparse exchange (Hoefler, Siebert & Lumsdaine 2010, "NBX"): a
    // synchronous send to each rank that gets something, receives of
    // whatever arrives, and a non-blocking barrier entered once this rank's
    // sends have all been received; when the barrier completes, every
    // message of the exchange has been. Messages go only between the ranks
    // that have something for each other (the boxes next to one another)
    // instead of an all-to-all of sizes that every rank pays for every
    // other. A rank can run at most one exchange ahead of another, so two
    // alternating tags keep consecutive exchanges apart.
    const int tag = 100 + static_cast<int>(exchange_sequence_++ % 2);
    const std::size_t n = send.size();
    std::vector<std::vector<std::byte>> received(n);
    received[static_cast<std::size_t>(rank_)] = send[static_cast<std::size_t>(rank_)];
    std::vector<MPI_Request> sends;
    for (std::size_t r = 0; r < n; ++r) {
      if (static_cast<int>(r) == rank_ || send[r].empty()) continue;
      sends.emplace_back();
      check(MPI_Issend(send[r].data(), as_count(send[r].size(), "exchange"), MPI_BYTE, static_cast<int>(r), tag,
                       MPI_COMM_WORLD, &sends.back()),
            "MPI_Issend (exchange)");
    }
    MPI_Request barrier = MPI_REQUEST_NULL;
    bool in_barrier = false;
    for (;;) {
      int arrived = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe (exchange)");
      if (arrived) {
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        std::vector<std::byte>& bytes = received[static_cast<std::size_t>(status.MPI_SOURCE)];
        bytes.resize(static_cast<std::size_t>(count));
        check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
              "MPI_Recv (exchange)");
        continue;
      }
      if (!in_barrier) {
        int sent = 0;
        check(MPI_Testall(static_cast<int>(sends.size()), sends.data(), &sent, MPI_STATUSES_IGNORE),
              "MPI_Testall (exchange)");
        if (sent) {
          check(MPI_Ibarrier(MPI_COMM_WORLD, &barrier), "MPI_Ibarrier (exchange)");
          in_barrier = true;
        }
      } else {
        int done = 0;
        check(MPI_Test(&barrier, &done, MPI_STATUS_IGNORE), "MPI_Test (exchange)");
        if (done) break;
      }
      // Nothing yet: let another process have the core, as MPI's own
      // blocking calls do when ranks outnumber cores (mpirun
      // --oversubscribe); with a core each it returns at once.
      std::this_thread::yield();
    }
    return received;
  }
#endif
  return send;
}

std::vector<std::vector<std::byte>> MpiContext::gather(const std::vector<std::byte>& mine) const {
#ifdef DAMSPH_HAVE_MPI
  if (active_) {
    // Rank by rank, in pieces of at most 1 GiB: the whole run's particles
    // on rank 0 pass MPI's int count (2 GiB) from about 22 M particles,
    // which one MPI_Gatherv could not take.
    const std::uint64_t size = mine.size();
    std::vector<std::uint64_t> sizes(static_cast<std::size_t>(size_));
    check(MPI_Gather(&size, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, 0, MPI_COMM_WORLD),
          "MPI_Gather (sizes)");
    std::vector<std::vector<std::byte>> out;
    if (rank_ == 0) {
      out.resize(static_cast<std::size_t>(size_));
      out[0] = mine;
      for (int r = 1; r < size_; ++r) {
        std::vector<std::byte>& bytes = out[static_cast<std::size_t>(r)];
        bytes.resize(static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)]));
        for (std::size_t at = 0; at < bytes.size(); at += kPiece)
          check(MPI_Recv(bytes.data() + at, static_cast<int>(std::min(kPiece, bytes.size() - at)), MPI_BYTE, r, 0,
                         MPI_COMM_WORLD, MPI_STATUS_IGNORE),
                "MPI_Recv (gather)");
      }
    } else {
      for (std::size_t at = 0; at < mine.size(); at += kPiece)
        check(MPI_Send(mine.data() + at, static_cast<int>(std::min(kPiece, mine.size() - at)), MPI_BYTE, 0, 0,
                       MPI_COMM_WORLD),
              "MPI_Send (gather)");
    }
    return out;
  }
#endif
  return {mine};
}

void MpiContext::broadcast(std::vector<std::byte>& bytes) const {
#ifdef DAMSPH_HAVE_MPI
  if (active_) {
    std::uint64_t size = bytes.size();
    check(MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast (size)");
    bytes.resize(static_cast<std::size_t>(size));
    for (std::size_t at = 0; at < bytes.size(); at += kPiece) {
      const std::size_t n = std::min(kPiece, bytes.size() - at);
      check(MPI_Bcast(bytes.data() + at, static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
    }
  }
#else
  (void)bytes;
#endif
}

std::string MpiContext::broadcast(const std::string& text) const {
  std::vector<std::byte> bytes(text.size());
  if (!text.empty()) std::memcpy(bytes.data(), text.data(), text.size());
  broadcast(bytes);
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

namespace {
const MpiContext* g_world = nullptr;
}  // namespace

const MpiContext& mpi_world() {
  static MpiContext single(nullptr, nullptr);  // not launched: one rank, no MPI
  return g_world ? *g_world : single;
}

void set_mpi_world(const MpiContext* world) { g_world = world; }

void MpiContext::barrier() const {
#ifdef DAMSPH_HAVE_MPI
  if (active_) check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
#endif
}

void MpiContext::abort(int code) const {
#ifdef DAMSPH_HAVE_MPI
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace damsph
