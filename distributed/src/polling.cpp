#include "polling.hpp"

#include <algorithm>
#include <stdexcept>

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
  Pending& p = pending_.emplace_back();
  p.bytes = std::move(bytes);
  check(MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD,
                  &p.request),
        "MPI_Isend");
}

void Outbox::flush() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    it = done ? pending_.erase(it) : std::next(it);
  }
}

}  // namespace modopt::distributed
