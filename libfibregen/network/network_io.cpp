// read_network / write_network: choose the encoding by extension, stream the file through
// the SAX reader or the writer (network_reader.cpp, network_writer.cpp), validate, and
// write atomically.
#include "network/network_io.hpp"

#include "network/input_error.hpp"
#include "network/network_codec.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace fg {

Network read_network(const std::filesystem::path& file) {
  const NetworkEncoding encoding = network_encoding(file);
  Network network = parse_network(file, encoding);
  validate_network(network, file.string());
  return network;
}

void write_network(const std::filesystem::path& file, const Network& network) {
  const NetworkEncoding encoding = network_encoding(file);
  // Never write a file that read_network would refuse.
  validate_network(network, file.string());

  auto tmp = file;
  tmp += ".tmp";
  std::FILE* out = std::fopen(tmp.c_str(), "wb");
  if (!out)
    throw std::runtime_error(fmt::format("{}: cannot create network file: {}", tmp.string(),
                                         std::generic_category().message(errno)));
  const auto discard = [&] {
    std::fclose(out);
    std::filesystem::remove(tmp);
  };
  try {
    emit_network(out, network, encoding);
  } catch (const std::system_error& e) {
    discard();
    throw std::runtime_error(fmt::format("{}: cannot write network file: {}", tmp.string(), e.code().message()));
  } catch (...) {
    discard();
    throw;
  }
  if (std::fclose(out) != 0) {
    const int err = errno;
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("{}: cannot write network file: {}", tmp.string(),
                                         std::generic_category().message(err)));
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace fg
