#pragma once
// MPI for this process. It is initialised only when an MPI launcher started the process
// (mpiexec, or srun with an MPI plugin: the launcher's environment says so), so a plain
// `modopt search` never touches MPI and runs as one rank of one.
namespace modopt::distributed {

class Session {
 public:
  // MPI_Init_thread asking for MPI_THREAD_SERIALIZED (rank 0 talks from one thread per batch);
  // MPI errors are returned, not fatal. Throws std::runtime_error when MPI cannot start.
  Session();
  ~Session();  // MPI_Finalize
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  int ranks_on_node() const { return ranks_on_node_; }  // sharing this machine's cores

 private:
  bool initialised_ = false;
  int rank_ = 0, size_ = 1, ranks_on_node_ = 1;
};

}  // namespace modopt::distributed
