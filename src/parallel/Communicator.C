#include "Communicator.H"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace scour::parallel
{

namespace
{

void check(int rc, const char* call)
{
    if (rc != MPI_SUCCESS)
    {
        throw std::runtime_error(std::string("MPI: ") + call + " failed (code " +
                                 std::to_string(rc) + ")");
    }
}

// Adds the wall time of its scope to a total.
class CallTimer
{
public:
    explicit CallTimer(double& total) : total_(total), start_(MPI_Wtime()) {}
    ~CallTimer() { total_ += MPI_Wtime() - start_; }
    CallTimer(const CallTimer&) = delete;
    CallTimer& operator=(const CallTimer&) = delete;

private:
    double& total_;
    double start_;
};

} // namespace

MpiSession::MpiSession(int& argc, char**& argv)
{
    check(MPI_Init(&argc, &argv), "MPI_Init");
}

MpiSession::~MpiSession()
{
    MPI_Finalize();
}

Communicator::Communicator(MPI_Comm comm) : comm_(comm)
{
    check(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(comm_, &size_), "MPI_Comm_size");
    MPI_Comm local = MPI_COMM_NULL;
    check(MPI_Comm_split_type(comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local),
          "MPI_Comm_split_type");
    check(MPI_Comm_rank(local, &localRank_), "MPI_Comm_rank");
    check(MPI_Comm_size(local, &localSize_), "MPI_Comm_size");
    MPI_Comm_free(&local);
}

void Communicator::timedBcast(void* data, int bytes, int root)
{
    const CallTimer t(seconds_);
    check(MPI_Bcast(data, bytes, MPI_BYTE, root, comm_), "MPI_Bcast");
}

void Communicator::broadcast(std::vector<char>& bytes, int root)
{
    std::uint64_t n = bytes.size();
    timedBcast(&n, int(sizeof n), root);
    bytes.resize(std::size_t(n));
    if (n > 0)
    {
        timedBcast(bytes.data(), int(n), root);
    }
}

void Communicator::maxAll(double* values, int n)
{
    const CallTimer t(seconds_);
    check(MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce");
}

void Communicator::sumAll(std::uint64_t* values, int n)
{
    const CallTimer t(seconds_);
    check(MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_UINT64_T, MPI_SUM, comm_), "MPI_Allreduce");
}

double Communicator::maxAll(double value)
{
    maxAll(&value, 1);
    return value;
}

std::uint64_t Communicator::sumAll(std::uint64_t value)
{
    sumAll(&value, 1);
    return value;
}

std::vector<double> Communicator::allGather(double value)
{
    const CallTimer t(seconds_);
    const std::size_t ranks = std::size_t(size_);
    std::vector<double> all(ranks, 0.0);
    check(MPI_Allgather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm_), "MPI_Allgather");
    return all;
}

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send)
{
    PendingExchange x(*this, send);
    x.complete();
    std::vector<std::vector<char>> out(static_cast<std::size_t>(size_));
    for (int r = 0; r < size_; ++r)
    {
        out[std::size_t(r)] = x.received(r);
    }
    return out;
}

PendingExchange::PendingExchange(Communicator& comm, std::vector<std::vector<char>> send)
    : comm_(comm), send_(std::move(send))
{
    const CallTimer t(comm_.seconds_);
    const int size = comm_.size_;
    if (int(send_.size()) != size)
    {
        throw std::logic_error("Communicator::exchange: one buffer per rank expected");
    }
    const std::size_t ranks = std::size_t(size);
    sendCount_.assign(ranks, 0);
    recvCount_.assign(ranks, 0);
    recv_.resize(ranks);
    handed_.assign(ranks, false);
    for (int r = 0; r < size; ++r)
    {
        if (r != comm_.rank_)
        {
            sendCount_[std::size_t(r)] = int(send_[std::size_t(r)].size());
        }
    }
    check(MPI_Ialltoall(sendCount_.data(), 1, MPI_INT, recvCount_.data(), 1, MPI_INT, comm_.comm_,
                        &sizes_),
          "MPI_Ialltoall");
    // A message to itself is not sent: it is handed over.
    recv_[std::size_t(comm_.rank_)].swap(send_[std::size_t(comm_.rank_)]);
    selfPending_ = !recv_[std::size_t(comm_.rank_)].empty();
}

void PendingExchange::post()
{
    if (posted_)
    {
        return;
    }
    const CallTimer t(comm_.seconds_);
    check(MPI_Wait(&sizes_, MPI_STATUS_IGNORE), "MPI_Wait (MPI_Ialltoall)");
    const int size = comm_.size_;
    for (int r = 0; r < size; ++r)
    {
        std::vector<char>& in = recv_[std::size_t(r)];
        if (r != comm_.rank_ && recvCount_[std::size_t(r)] > 0)
        {
            in.resize(std::size_t(recvCount_[std::size_t(r)]));
            recvRequests_.emplace_back();
            recvRank_.push_back(r);
            check(MPI_Irecv(in.data(), int(in.size()), MPI_BYTE, r, 17, comm_.comm_,
                            &recvRequests_.back()),
                  "MPI_Irecv");
        }
    }
    for (int r = 0; r < size; ++r)
    {
        const std::vector<char>& out = send_[std::size_t(r)];
        if (r != comm_.rank_ && !out.empty())
        {
            sendRequests_.emplace_back();
            check(MPI_Isend(out.data(), int(out.size()), MPI_BYTE, r, 17, comm_.comm_,
                            &sendRequests_.back()),
                  "MPI_Isend");
        }
    }
    posted_ = true;
}

int PendingExchange::next()
{
    if (selfPending_)
    {
        selfPending_ = false;
        return comm_.rank_;
    }
    post();
    if (!done_)
    {
        const CallTimer t(comm_.seconds_);
        int index = MPI_UNDEFINED;
        if (!recvRequests_.empty())
        {
            check(MPI_Waitany(int(recvRequests_.size()), recvRequests_.data(), &index,
                              MPI_STATUS_IGNORE),
                  "MPI_Waitany");
        }
        if (index != MPI_UNDEFINED)
        {
            const int r = recvRank_[std::size_t(index)];
            handed_[std::size_t(r)] = true;
            return r;
        }
        check(MPI_Waitall(int(sendRequests_.size()), sendRequests_.data(), MPI_STATUSES_IGNORE),
              "MPI_Waitall");
        done_ = true;
    }
    // After complete(): the messages not handed out yet.
    for (int r : recvRank_)
    {
        if (!handed_[std::size_t(r)])
        {
            handed_[std::size_t(r)] = true;
            return r;
        }
    }
    return -1;
}

void PendingExchange::complete()
{
    post();
    if (!done_)
    {
        const CallTimer t(comm_.seconds_);
        check(MPI_Waitall(int(recvRequests_.size()), recvRequests_.data(), MPI_STATUSES_IGNORE),
              "MPI_Waitall");
        check(MPI_Waitall(int(sendRequests_.size()), sendRequests_.data(), MPI_STATUSES_IGNORE),
              "MPI_Waitall");
        done_ = true;
    }
}

std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& bytes, int root)
{
    const CallTimer t(seconds_);
    const int n = int(bytes.size());
    std::vector<int> counts(rank_ == root ? std::size_t(size_) : 0);
    check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm_), "MPI_Gather");
    std::vector<int> displs(counts.size(), 0);
    std::vector<char> all;
    if (rank_ == root)
    {
        int total = 0;
        for (std::size_t r = 0; r < counts.size(); ++r)
        {
            displs[r] = total;
            total += counts[r];
        }
        all.resize(std::size_t(total));
    }
    check(MPI_Gatherv(bytes.data(), n, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE,
                      root, comm_),
          "MPI_Gatherv");
    std::vector<std::vector<char>> out;
    if (rank_ == root)
    {
        out.resize(std::size_t(size_));
        for (std::size_t r = 0; r < counts.size(); ++r)
        {
            out[r].assign(all.begin() + displs[r], all.begin() + displs[r] + counts[r]);
        }
    }
    return out;
}

void Communicator::abort(int code) const
{
    MPI_Abort(comm_, code);
    std::abort(); // MPI_Abort does not return
}

} // namespace scour::parallel
