// The MPI transport of a trade study, run by CTest under `mpiexec -n 3` (SAILCONE_MPI builds):
// every rank but 0 sends its chunks (r, r + K, ...) and rank 0 must receive each exactly
// once with its bytes intact: an empty text, a text with NUL and newline bytes, a chunk
// number above 2^32 (it travels in the payload, not the tag) and a 1 MB text. Without
// MPI the program checks that a session cannot be made.
#include "sailcone/trade/mpi_transport.hpp"

#include <cstdint>
#include <map>
#include <string>

#include <gtest/gtest.h>

namespace sailcone::trade {
namespace {

std::string text_of(std::size_t chunk) {
  switch (chunk % 4) {
    case 0:
      return {};
    case 1:
      return std::string("a\0b\nc", 5);
    case 2:
      return std::string(1u << 20, static_cast<char>('A' + chunk % 26));
    default:
      return "chunk " + std::to_string(chunk) + "\n";
  }
}

TEST(MpiTransport, EveryChunkArrivesOnceAtRootWithItsBytes) {
  if (!mpi_built()) {
    EXPECT_EQ(mpi_session_if_launched(), nullptr);
    EXPECT_THROW(MpiSession{}, std::runtime_error);
    return;
  }
  const std::unique_ptr<MpiSession> s = mpi_session_if_launched();
  ASSERT_NE(s, nullptr) << "run under mpiexec (OMPI_COMM_WORLD_SIZE unset)";
  ASSERT_GE(s->ranks(), 2u);
  // Root decides the study's size; every rank learns it.
  const std::size_t chunks = s->broadcast(s->rank() == 0 ? 9 : 0);
  ASSERT_EQ(chunks, 9u);
  const std::size_t big = std::size_t{1} << 33;  // a chunk number no MPI tag could hold
  auto number = [&](std::size_t c) { return c == chunks - 1 ? big + c : c; };
  if (s->rank() != 0) {
    for (std::size_t c = s->rank(); c < chunks; c += s->ranks()) s->send(number(c), text_of(c));
  } else {
    std::size_t expected = 0;
    for (std::size_t c = 0; c < chunks; ++c) expected += c % s->ranks() != 0;
    std::map<std::size_t, std::string> got;
    while (got.size() < expected) {
      if (auto m = s->poll()) {
        EXPECT_TRUE(got.emplace(m->first, m->second).second) << "chunk " << m->first << " twice";
      }
    }
    EXPECT_FALSE(s->poll().has_value());
    for (std::size_t c = 0; c < chunks; ++c) {
      if (c % s->ranks() == 0) continue;
      ASSERT_EQ(got.count(number(c)), 1u) << c;
      EXPECT_EQ(got[number(c)], text_of(c)) << c;
    }
  }
  (void)s->broadcast(0);  // nobody finalizes while root still receives
}

}  // namespace
}  // namespace sailcone::trade
