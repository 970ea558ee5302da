#include "sailcone/trade/mpi_transport.hpp"
#include "sailcone/exceptions.hpp"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#ifdef SAILCONE_WITH_MPI
#include <mpi.h>
#endif

namespace sailcone::trade {

namespace {
[[maybe_unused]] constexpr int chunk_tag = 7;
}

#ifdef SAILCONE_WITH_MPI

bool mpi_built() {
  return true;
}

MpiSession::MpiSession() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw analysis_error("MPI_Init_thread failed");
  }
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw analysis_error("the MPI library does not provide MPI_THREAD_FUNNELED");
  }
  int r = 0, n = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  rank_ = static_cast<std::size_t>(r);
  ranks_ = static_cast<std::size_t>(n);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

void MpiSession::send(std::size_t chunk, const std::string& text) {
  // The chunk number travels in the first 8 bytes (tags are too small for big studies).
  std::vector<char> buf(sizeof(std::uint64_t) + text.size());
  const auto c = static_cast<std::uint64_t>(chunk);
  std::memcpy(buf.data(), &c, sizeof c);
  std::memcpy(buf.data() + sizeof c, text.data(), text.size());
  if (MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_CHAR, 0, chunk_tag, MPI_COMM_WORLD) != MPI_SUCCESS) {
    throw analysis_error("MPI_Send of a trade chunk failed");
  }
}

std::optional<std::pair<std::size_t, std::string>> MpiSession::poll() {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(MPI_ANY_SOURCE, chunk_tag, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&st, MPI_CHAR, &count);
  std::vector<char> buf(static_cast<std::size_t>(count));
  MPI_Recv(buf.data(), count, MPI_CHAR, st.MPI_SOURCE, chunk_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::uint64_t c = 0;
  std::memcpy(&c, buf.data(), sizeof c);
  return std::pair{static_cast<std::size_t>(c), std::string(buf.data() + sizeof c, buf.size() - sizeof c)};
}

std::size_t MpiSession::broadcast(std::size_t value) const {
  auto v = static_cast<unsigned long long>(value);
  MPI_Bcast(&v, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  return static_cast<std::size_t>(v);
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

std::unique_ptr<MpiSession> mpi_session_if_launched() {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE")) return nullptr;
  return std::make_unique<MpiSession>();
}

#else

bool mpi_built() {
  return false;
}
MpiSession::MpiSession() {
  throw analysis_error("sailcone was built without MPI (cmake -DSAILCONE_MPI=ON)");
}
MpiSession::~MpiSession() = default;
void MpiSession::send(std::size_t, const std::string&) {}
std::optional<std::pair<std::size_t, std::string>> MpiSession::poll() {
  return std::nullopt;
}
std::size_t MpiSession::broadcast(std::size_t value) const {
  return value;
}
void MpiSession::abort(int code) const {
  std::exit(code);
}
std::unique_ptr<MpiSession> mpi_session_if_launched() {
  return nullptr;
}

#endif

}  // namespace sailcone::trade
