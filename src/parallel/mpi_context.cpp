#include "parallel/mpi_context.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>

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
    const std::size_t n = send.size();
    std::vector<int> send_count(n), recv_count(n), send_at(n), recv_at(n);
    std::size_t total = 0;
    for (std::size_t r = 0; r < n; ++r) {
      send_count[r] = as_count(send[r].size(), "exchange");
      send_at[r] = as_count(total, "exchange");
      total += send[r].size();
    }
    std::vector<std::byte> out_buffer;
    out_buffer.reserve(total);
    for (const auto& b : send) out_buffer.insert(out_buffer.end(), b.begin(), b.end());
    check(MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, MPI_COMM_WORLD),
          "MPI_Alltoall (exchange sizes)");
    std::size_t in_total = 0;
    for (std::size_t r = 0; r < n; ++r) {
      recv_at[r] = as_count(in_total, "exchange");
      in_total += static_cast<std::size_t>(recv_count[r]);
    }
    std::vector<std::byte> in_buffer(in_total);
    check(MPI_Alltoallv(out_buffer.data(), send_count.data(), send_at.data(), MPI_BYTE, in_buffer.data(),
                        recv_count.data(), recv_at.data(), MPI_BYTE, MPI_COMM_WORLD),
          "MPI_Alltoallv (exchange)");
    std::vector<std::vector<std::byte>> received(n);
    for (std::size_t r = 0; r < n; ++r)
      received[r].assign(in_buffer.begin() + recv_at[r], in_buffer.begin() + recv_at[r] + recv_count[r]);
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
    constexpr std::size_t piece = std::size_t{1} << 30;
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
        for (std::size_t at = 0; at < bytes.size(); at += piece)
          check(MPI_Recv(bytes.data() + at, static_cast<int>(std::min(piece, bytes.size() - at)), MPI_BYTE, r, 0,
                         MPI_COMM_WORLD, MPI_STATUS_IGNORE),
                "MPI_Recv (gather)");
      }
    } else {
      for (std::size_t at = 0; at < mine.size(); at += piece)
        check(MPI_Send(mine.data() + at, static_cast<int>(std::min(piece, mine.size() - at)), MPI_BYTE, 0, 0,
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
    constexpr std::size_t piece = std::size_t{1} << 30;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
      const std::size_t n = std::min(piece, bytes.size() - at);
      check(MPI_Bcast(bytes.data() + at, static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
    }
  }
#else
  (void)bytes;
#endif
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
