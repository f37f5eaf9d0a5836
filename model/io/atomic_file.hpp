// Atomic file replacement: a file on disk is either its old complete version or
// its new complete version, never a partly written one, even across a crash or
// power loss.
//
// Contract of write_atomically(target, writer)
// - writer receives a temporary path in target's directory (same filesystem,
//   so the final rename is atomic) and must create a complete file there and
//   close it before returning; an H5File must be close()d or destroyed inside
//   the writer.
// - After writer returns, the temporary file is fsynced, renamed over target and
//   target's directory is fsynced, so the new name itself is durable.
// - If writer throws (or the fsync or rename fails), the temporary is removed,
//   target is left untouched and the exception propagates.
// - If only the final directory fsync fails, target already holds the new
//   content but may revert after a crash; that is reported as an exception too.
// - Concurrent writers of the same target in different processes or threads
//   get different temporaries; the last rename wins.
// - target is replaced as a name: a symbolic link at target is replaced by the
//   new file, not written through.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace granular {

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& writer);

// For small text outputs such as CSV summaries.
void write_text_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace granular
