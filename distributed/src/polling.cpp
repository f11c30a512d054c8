#include "polling.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace modopt::distributed {
namespace {

void check(int rc, const char* call) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(std::string("MPI: ") + call + " failed: " + std::string(text, length));
}

}  // namespace

std::chrono::microseconds Backoff::next() {
  us_ = std::clamp(2 * us_, 20L, 1000L);
  return std::chrono::microseconds(us_);
}

bool poll(Incoming& message, int source) {
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return false;
  int count = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  message.source = status.MPI_SOURCE;
  message.tag = status.MPI_TAG;
  message.bytes.assign(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return true;
}

void Outbox::send(int destination, int tag, std::string bytes) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a message of " + std::to_string(bytes.size()) + " bytes is over the 2 GiB limit");
  Pending& p = pending_.emplace_back();
  p.bytes = std::move(bytes);
  const int rc = MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD,
                           &p.request);
  if (rc != MPI_SUCCESS) pending_.pop_back();  // no request to test later
  check(rc, "MPI_Isend");
}

void Outbox::flush() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    it = done ? pending_.erase(it) : std::next(it);
  }
}

}  // namespace modopt::distributed
