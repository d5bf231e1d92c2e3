#pragma once
// Particles as bytes for MPI messages: rows of a ParticleSet (all of a particle's state, the
// optional arrays included where the set has them) with the particle's order tag (OrderTag.H in
// DistributedEngine.H: its place in the serial run's particle order).  A block is a count, the
// presence flags of the optional arrays and the rows; a message may hold several blocks.

#include "core/ParticleSet.H"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace scour::parallel
{

class ByteWriter
{
public:
    template <class T> void put(const T& value)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::size_t at = bytes_.size();
        bytes_.resize(at + sizeof(T));
        std::memcpy(bytes_.data() + at, &value, sizeof(T));
    }
    std::vector<char>& bytes() { return bytes_; }

private:
    std::vector<char> bytes_;
};

class ByteReader
{
public:
    explicit ByteReader(const std::vector<char>& bytes) : bytes_(bytes) {}
    template <class T> T get()
    {
        static_assert(std::is_trivially_copyable_v<T>);
        if (at_ + sizeof(T) > bytes_.size())
        {
            throw std::runtime_error("parallel: truncated message");
        }
        T value;
        std::memcpy(&value, bytes_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return value;
    }
    bool atEnd() const { return at_ == bytes_.size(); }

private:
    const std::vector<char>& bytes_;
    std::size_t at_ = 0;
};

// Which optional arrays of a ParticleSet are present (one value per particle).
std::uint32_t optionalFlags(const sph::ParticleSet& ps);

// Appends one block: the rows "rows" of ps with their tags (tags[k] for rows[k]).
void packBlock(ByteWriter& out, const sph::ParticleSet& ps, const std::vector<std::size_t>& rows,
               const std::vector<std::uint64_t>& tags);

// Reads one block and appends its rows to ps and its tags to tags.  The optional arrays of a
// non-empty block must match those already in ps (unless ps is empty).
void unpackBlock(ByteReader& in, sph::ParticleSet& ps, std::vector<std::uint64_t>& tags);

// The rows of ps in the order of "order" (a permutation or a selection), optional arrays included.
sph::ParticleSet selectRows(const sph::ParticleSet& ps, const std::vector<std::size_t>& order);

} // namespace scour::parallel
