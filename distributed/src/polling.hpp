#pragma once
// MPI point-to-point as the distributed search uses it. Every wait polls and sleeps instead of
// blocking in MPI: Open MPI's blocking calls spin a core, and the evaluations need every core.
// MPI errors throw std::runtime_error naming the call.
#include <chrono>
#include <list>
#include <string>

#include <mpi.h>

namespace modopt::distributed {

// Sleeps between polls: 20 µs, doubling to 1 ms while nothing happens.
class Backoff {
 public:
  std::chrono::microseconds next();
  void reset() { us_ = 0; }

 private:
  long us_ = 0;
};

struct Incoming {
  int source = 0, tag = 0;
  std::string bytes;
};

// A message that has arrived (from `source`, or anyone), without waiting; false if none.
bool poll(Incoming& message, int source = MPI_ANY_SOURCE);

// Messages on their way out; each keeps its bytes until MPI has sent them.
class Outbox {
 public:
  void send(int destination, int tag, std::string bytes);
  void flush();  // forgets those sent
  bool empty() const { return pending_.empty(); }

 private:
  struct Pending {
    std::string bytes;
    MPI_Request request;
  };
  std::list<Pending> pending_;  // a list: the bytes do not move while MPI reads them
};

}  // namespace modopt::distributed
