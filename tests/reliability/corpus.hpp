#pragma once
// The crafted bad inputs of tests/reliability/corpus/ (written by make_corpus.py) and the checks every
// corpus test makes: the error has the expected type, and its message names the file and the fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

namespace corpus {

inline std::filesystem::path file(const std::string& name) { return std::filesystem::path(PFSPH_CORPUS_DIR) / name; }

// The message of the `Error` that `action` throws; a failure if it throws nothing or something else.
template <class Error, class Action>
std::string errorOf(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type, message: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error";
  return "";
}

inline void expectMentions(const std::string& message, std::initializer_list<std::string> parts) {
  for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

//! Largest single operator-new request since the last reset (allocation_probe.cpp).
std::size_t largestAllocation();
void resetLargestAllocation();

}  // namespace corpus
