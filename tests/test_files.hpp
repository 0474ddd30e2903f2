// Whole-file reading and writing for the tests (shared by test_run.cpp and the
// picture tests' plots_test_case.hpp).
#pragma once

#include <fstream>
#include <iterator>
#include <string>

namespace test_files {

// The bytes of the file at path ("" when it cannot be read).
inline std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Writes text to the file at path, replacing it.
inline void spit(const std::string& path, const std::string& text)
{
    std::ofstream out(path, std::ios::binary);
    out << text;
}

}  // namespace test_files
