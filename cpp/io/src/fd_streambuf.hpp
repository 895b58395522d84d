// An output stream buffer over a POSIX file descriptor, for the files std::ofstream cannot
// open (an O_TMPFILE descriptor has no name). It keeps the errno of the first failed write
// (ENOSPC, EFBIG, ...), which a std::ostream would reduce to its badbit; after a failure it
// writes nothing more. It never closes the descriptor.
#pragma once

#include <streambuf>
#include <vector>

namespace microimpact {

class FdStreambuf : public std::streambuf {
public:
    explicit FdStreambuf(int fd);
    FdStreambuf(const FdStreambuf&) = delete;
    FdStreambuf& operator=(const FdStreambuf&) = delete;

    // errno of the first failure, 0 while every write succeeded.
    int error() const { return error_; }

protected:
    int_type overflow(int_type ch) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

private:
    bool write_all(const char* data, std::size_t n);
    bool drain();
    int fd_;
    int error_ = 0;
    std::vector<char> buffer_;
};

// write(2) until all of `n` bytes are written, through short writes and EINTR; the errno of
// the failure, or 0.
int write_fully(int fd, const char* data, std::size_t n);

}  // namespace microimpact
