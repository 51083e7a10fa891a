// Test support shared by the malformed-input tables (tests/io, tests/world):
// text assembly, a scratch directory per case, and the check that a reader
// rejects its input with an InputError whose message names what it must.
#ifndef SALIENT_TESTS_TESTING_INPUT_ERRORS_H_
#define SALIENT_TESTS_TESTING_INPUT_ERRORS_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "salient/io/error.h"

namespace salient {
namespace testing_support {

// Returns the lines joined, each ended by "\n".
inline std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// Returns the message of the InputError `f` throws, or "" (and fails the
// test) when it throws nothing or something else.
inline std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-InputError exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "accepted malformed input";
  return "";
}

// Expects every fragment to occur in `message`.
inline void ExpectFragments(const std::string& message, const std::vector<std::string>& fragments) {
  for (const std::string& f : fragments) {
    EXPECT_NE(message.find(f), std::string::npos)
        << "message \"" << message << "\" lacks \"" << f << "\"";
  }
}

// A fresh directory <gtest temp>/<prefix>_<pid>_<name>, removed with its
// contents on destruction.
class ScratchDir {
 public:
  ScratchDir(const std::string& prefix, const std::string& name)
      : dir_(std::filesystem::path(::testing::TempDir()) /
             (prefix + "_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  // Writes `contents` (bytes as given) to `name` in the directory; returns
  // its path.
  std::string Write(const std::string& name, const std::string& contents) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p.string();
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace testing_support
}  // namespace salient

#endif  // SALIENT_TESTS_TESTING_INPUT_ERRORS_H_
