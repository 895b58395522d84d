#include "fd_streambuf.hpp"

#include <cerrno>

#include <unistd.h>

namespace microimpact {
namespace {

constexpr std::size_t buffer_size = 1 << 16;

}  // namespace

int write_fully(int fd, const char* data, std::size_t n) {
    while (n > 0) {
        const ssize_t written = ::write(fd, data, n);
        if (written < 0) {
            if (errno == EINTR) continue;
            return errno != 0 ? errno : EIO;
        }
        if (written == 0) return EIO;  // not expected of a file; never loop forever
        data += written;
        n -= static_cast<std::size_t>(written);
    }
    return 0;
}

FdStreambuf::FdStreambuf(int fd) : fd_(fd), buffer_(buffer_size) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool FdStreambuf::write_all(const char* data, std::size_t n) {
    if (error_ == 0) error_ = write_fully(fd_, data, n);
    return error_ == 0;
}

bool FdStreambuf::drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return n == 0 ? error_ == 0 : write_all(buffer_.data(), n);
}

FdStreambuf::int_type FdStreambuf::overflow(int_type ch) {
    if (!drain()) return traits_type::eof();
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
    return ch;
}

std::streamsize FdStreambuf::xsputn(const char* s, std::streamsize n) {
    if (n > epptr() - pptr() && !drain()) return 0;
    // Larger than the whole buffer: written as it is, without copying it.
    if (n > epptr() - pptr()) return write_all(s, static_cast<std::size_t>(n)) ? n : 0;
    traits_type::copy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
}

int FdStreambuf::sync() { return drain() ? 0 : -1; }

}  // namespace microimpact
