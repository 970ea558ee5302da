// sailcone — the MPI transport of a trade study (build option SAILCONE_MPI, OpenMPI).
// Under `mpirun -n K sailcone trade FILE`, rank r evaluates chunks r, r + K, ... with its
// own threads and sends each finished chunk to rank 0, which writes everything in index
// order: the same files as one process. MPI is initialized (MPI_THREAD_FUNNELED: only the
// main thread calls MPI) only when the process was started by an MPI launcher, so the plain
// tool never pays for it.
#pragma once

#include <cstddef>
#include <memory>

#include "sailcone/trade/trade_runner.hpp"

namespace sailcone::trade {

/// Whether this build has MPI.
[[nodiscard]] bool mpi_built();

/// An MPI session for the life of the object, with the transport of run_trade.
class MpiSession : public Transport {
 public:
  MpiSession();
  ~MpiSession() override;
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  [[nodiscard]] std::size_t rank() const override { return rank_; }
  [[nodiscard]] std::size_t ranks() const override { return ranks_; }
  void send(std::size_t chunk, const std::string& text) override;
  std::optional<std::pair<std::size_t, std::string>> poll() override;
  /// Root's value to every rank.
  [[nodiscard]] std::size_t broadcast(std::size_t value) const;
  /// Ends every rank at once (a failure on one rank would otherwise leave the rest waiting).
  [[noreturn]] void abort(int code) const;

 private:
  std::size_t rank_ = 0;
  std::size_t ranks_ = 1;
};

/// A session when built with MPI and started by mpirun/mpiexec (OMPI_COMM_WORLD_SIZE or
/// PMI_SIZE in the environment), else null.
[[nodiscard]] std::unique_ptr<MpiSession> mpi_session_if_launched();

}  // namespace sailcone::trade
