// SHA-256 (OpenSSL libcrypto) of strings and files, as lowercase hex: spec hashes in gains and
// certificates, file hashes in evidence manifests.
#ifndef IMSMC_ORACLE_SHA256_HPP
#define IMSMC_ORACLE_SHA256_HPP

#include <string>
#include <string_view>

namespace imsmc::oracle {

std::string sha256_hex(std::string_view data);
/// @throws InputError("io_error", path, ...) if the file cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SHA256_HPP
