#include "model/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace granular {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& target, const std::string& what) {
    throw std::runtime_error("atomic write of '" + target.string() + "': " + what);
}

std::string quoted_with_errno(const fs::path& path, int error) {
    return "'" + path.string() + "': " + std::strerror(error);
}

// Process and thread id together keep simultaneous writers of one target apart.
fs::path temporary_path_for(const fs::path& target) {
    fs::path temporary = target;
    temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(::gettid());
    return temporary;
}

void fsync_file(const fs::path& target, const fs::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(target, "cannot open temporary " + quoted_with_errno(file, errno));
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        fail(target, "cannot fsync temporary " + quoted_with_errno(file, error));
    }
    if (::close(fd) != 0) fail(target, "cannot close temporary " + quoted_with_errno(file, errno));
}

void fsync_directory(const fs::path& target, const fs::path& directory) {
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) fail(target, "replaced, but cannot open directory " + quoted_with_errno(directory, errno));
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    // Some filesystems cannot fsync a directory at all and say so with EINVAL;
    // nothing better is possible there, so that is not treated as a failure.
    if (result != 0 && error != EINVAL)
        fail(target, "replaced, but the rename may not survive a crash: cannot fsync directory " +
                         quoted_with_errno(directory, error));
}

}  // namespace

void write_atomically(const fs::path& target, const std::function<void(const fs::path& tmp)>& writer) {
    if (!target.has_filename()) fail(target, "target has no file name");
    const fs::path temporary = temporary_path_for(target);
    const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");

    // A leftover from a crashed run whose pid and tid were reused would otherwise
    // be mistaken for the writer's output if the writer wrote nothing.
    std::error_code ignored;
    fs::remove(temporary, ignored);

    try {
        writer(temporary);
        if (!fs::is_regular_file(temporary))
            fail(target, "the writer did not create the regular file '" + temporary.string() + "'");
        fsync_file(target, temporary);
        std::error_code rename_error;
        fs::rename(temporary, target, rename_error);
        if (rename_error)
            fail(target, "cannot rename '" + temporary.string() + "' over it: " + rename_error.message());
    } catch (...) {
        fs::remove(temporary, ignored);
        throw;
    }
    fsync_directory(target, directory);
}

void write_text_atomically(const fs::path& target, std::string_view content) {
    write_atomically(target, [content](const fs::path& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot create '" + temporary.string() + "' for writing");
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.close();
        if (!out) throw std::runtime_error("cannot write '" + temporary.string() + "'");
    });
}

}  // namespace granular
