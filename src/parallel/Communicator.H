#pragma once
// A thin wrapper over the MPI calls the distributed engine needs, timing every call so that the
// run can report the time spent communicating (including the wait for the slowest rank, which
// is where a load imbalance shows).  Message sizes are int (MPI's count type): up to 2 GiB per
// message.

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace scour::parallel
{

// MPI_Init / MPI_Finalize for the lifetime of main's scope.
class MpiSession
{
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
};

class Communicator;

// A personalised all-to-all in flight (Communicator::startExchange), in three non-blocking parts
// so that the caller works while the messages travel: the constructor posts the sizes
// (MPI_Ialltoall); post() waits for them and posts the messages (MPI_Irecv, MPI_Isend, only where
// the size is not zero); next() waits for any message (MPI_Waitany) and returns the rank it came
// from, or -1 once all have arrived, been handed out and the sends are complete (after
// complete(), next() hands out the messages already received).  The time inside these calls is
// the communicator's (seconds()).  A message to this rank itself is handed back first by next().
// An exception between the parts leaves requests pending: the run then ends with MPI_Abort (the
// callers' rule for errors inside a step), so the destructor does not wait for them.
class PendingExchange
{
public:
    PendingExchange(Communicator& comm, std::vector<std::vector<char>> send);
    PendingExchange(const PendingExchange&) = delete;
    PendingExchange& operator=(const PendingExchange&) = delete;

    void post();
    int next();
    const std::vector<char>& received(int rank) const { return recv_[std::size_t(rank)]; }
    // Waits for everything (post and next until -1): the blocking exchange.
    void complete();

private:
    Communicator& comm_;
    std::vector<std::vector<char>> send_, recv_;
    std::vector<int> sendCount_, recvCount_;
    MPI_Request sizes_ = MPI_REQUEST_NULL;
    std::vector<MPI_Request> recvRequests_, sendRequests_;
    std::vector<int> recvRank_; // the rank of each receive request
    std::vector<bool> handed_;  // by rank: handed out by next()
    bool posted_ = false, selfPending_ = false, done_ = false;
};

class Communicator
{
public:
    explicit Communicator(MPI_Comm comm = MPI_COMM_WORLD);

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }

    // bytes of the root replace those of the other ranks (resized to fit).
    void broadcast(std::vector<char>& bytes, int root = 0);
    // A trivially copyable value, from the root to all.
    template <class T> void broadcastValue(T& value, int root = 0)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        timedBcast(&value, int(sizeof(T)), root);
    }

    // Element-wise maximum / sum over all ranks, in place.
    void maxAll(double* values, int n);
    void sumAll(std::uint64_t* values, int n);
    double maxAll(double value);
    std::uint64_t sumAll(std::uint64_t value);
    // Every rank's value, in rank order.
    std::vector<double> allGather(double value);

    // Personalised all-to-all: send[r] goes to rank r (send.size() == size()); returns what each
    // rank sent to this one.  Sizes first (MPI_Alltoall), then non-blocking point-to-point
    // messages (only where the size is not zero), then a wait for all.
    std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send);
    // The same exchange, not waited for (PendingExchange above).
    std::unique_ptr<PendingExchange> startExchange(std::vector<std::vector<char>> send)
    {
        return std::make_unique<PendingExchange>(*this, std::move(send));
    }
    // This rank's place on its host (MPI_Comm_split_type, MPI_COMM_TYPE_SHARED): the ranks that
    // share its memory, and its index among them (rank-local device selection).
    int localRank() const { return localRank_; }
    int localSize() const { return localSize_; }

    // The bytes of every rank at the root (empty vectors elsewhere).
    std::vector<std::vector<char>> gather(const std::vector<char>& bytes, int root = 0);

    // Ends every rank of the job (after a fatal error on one rank only).
    [[noreturn]] void abort(int code) const;

    // Seconds spent inside the calls above since construction or the last reset.
    double seconds() const { return seconds_; }
    void resetSeconds() { seconds_ = 0; }

private:
    friend class PendingExchange;
    void timedBcast(void* data, int bytes, int root);

    MPI_Comm comm_;
    int rank_ = 0;
    int size_ = 1;
    int localRank_ = 0;
    int localSize_ = 1;
    double seconds_ = 0;
};

} // namespace scour::parallel
