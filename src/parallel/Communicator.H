#pragma once
// A thin wrapper over the MPI calls the distributed engine needs, timing every call so that the
// run can report the time spent communicating (including the wait for the slowest rank, which
// is where a load imbalance shows).  Message sizes are int (MPI's count type): up to 2 GiB per
// message.

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <type_traits>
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

    // The bytes of every rank at the root (empty vectors elsewhere).
    std::vector<std::vector<char>> gather(const std::vector<char>& bytes, int root = 0);

    // Ends every rank of the job (after a fatal error on one rank only).
    [[noreturn]] void abort(int code) const;

    // Seconds spent inside the calls above since construction or the last reset.
    double seconds() const { return seconds_; }
    void resetSeconds() { seconds_ = 0; }

private:
    void timedBcast(void* data, int bytes, int root);

    MPI_Comm comm_;
    int rank_ = 0;
    int size_ = 1;
    double seconds_ = 0;
};

} // namespace scour::parallel
