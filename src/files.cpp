// Reading decks and writing outputs safely (files.hpp).
#include "files.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace mistflut {

namespace {

// The directory holding path, lexically: "a/b" -> "a", "b" -> ".", "/a" -> "/".
std::string parent_of(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

// 0 when an empty file can be created (and is removed again) in dir, else errno.
int probe_writable(const std::string& dir)
{
    const std::string probe = dir + "/.mistflut-probe." + std::to_string(getpid());
    const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) return errno;
    close(fd);
    unlink(probe.c_str());
    return 0;
}

// Writes text to path ("wb"); 0 or the errno of the failing call, *opened
// false when the file could not be opened.
int write_file(const std::string& path, const std::string& text, bool* opened)
{
    std::FILE* out = std::fopen(path.c_str(), "wb");
    *opened = out != nullptr;
    if (!out) return errno ? errno : EIO;
    const bool ok = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    const int err = errno;
    const bool closed = std::fclose(out) == 0;
    if (ok && closed) return 0;
    const int why = ok ? errno : err;
    return why ? why : EIO;
}

}  // namespace

std::string read_deck_text(const std::string& path, std::istream& in, InputFiles& inputs)
{
    struct stat st;
    if (path == "-") {
        if (fstat(STDIN_FILENO, &st) == 0 && S_ISREG(st.st_mode) && &in == &std::cin)
            inputs.push_back(InputFile{st.st_dev, st.st_ino, "<stdin>"});
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    const auto cannot = [&](int err) {
        return BadInput{path + ": error: cannot read the deck: " + std::strerror(err)};
    };
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw cannot(EISDIR);
    std::ifstream file(path, std::ios::binary);
    if (!file) throw cannot(errno);
    if (stat(path.c_str(), &st) == 0) inputs.push_back(InputFile{st.st_dev, st.st_ino, path});
    try {  // libstdc++'s filebuf throws on a read error (EIO, ...)
        return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
        throw cannot(errno);
    }
}

void refuse_input(const std::string& path, const InputFiles& inputs)
{
    struct stat st;
    if (stat(path.c_str(), &st) != 0) return;
    for (const InputFile& f : inputs)
        if (f.device == st.st_dev && f.inode == st.st_ino)
            throw BadInput{path + ": error: output would overwrite the input deck " + f.name};
}

std::string resolved_path(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    char* dir = realpath(parent_of(path).c_str(), nullptr);
    if (!dir) return path;
    const std::string out = std::string(dir) + "/" + name;
    std::free(dir);
    return out;
}

void check_listing_dir(const std::string& listing_path)
{
    struct stat st;
    if (stat(listing_path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            throw BadInput{listing_path + ": error: -o: is a directory; allowed a file name"};
        if (!S_ISREG(st.st_mode)) return;  // a device or FIFO is written in place
    }
    const std::string dir = parent_of(listing_path);
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw BadInput{listing_path + ": error: -o: directory " + dir + " does not exist"};
    // As for --csv: create and remove an empty file, since access() says yes
    // to root where no file can be made (/proc, /sys, a read-only mount).
    if (const int err = probe_writable(dir))
        throw BadInput{listing_path + ": error: -o: directory " + dir +
                       " is not writable: creating a file there failed: " + std::strerror(err)};
}

void make_output_dir(const std::string& dir, const std::string& option,
                     std::vector<std::string>& made)
{
    const auto cannot = [&](int err) {
        return BadInput{dir + ": error: " + option +
                        ": cannot create the directory: " + std::strerror(err)};
    };
    std::string path = dir;
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    std::vector<std::string> missing;  // innermost first
    for (std::string p = path;; p = parent_of(p)) {
        struct stat st;
        if (stat(p.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode)) throw cannot(missing.empty() ? EEXIST : ENOTDIR);
            break;
        }
        if (errno != ENOENT) throw cannot(errno);
        missing.push_back(p);
    }
    for (auto m = missing.rbegin(); m != missing.rend(); ++m) {
        if (mkdir(m->c_str(), 0777) == 0)
            made.push_back(*m);
        else if (errno != EEXIST)
            throw cannot(errno);
    }
    if (const int err = probe_writable(path))
        throw BadInput{
            dir + ": error: " + option +
            ": the directory is not writable: creating a file there failed: " + std::strerror(err)};
}

void remove_made_dirs(const std::vector<std::string>& made)
{
    for (auto m = made.rbegin(); m != made.rend(); ++m) rmdir(m->c_str());
}

void write_all(const std::map<std::string, std::string>& files)
{
    std::vector<std::pair<std::string, std::string>> done;  // temp, final
    const std::string suffix = ".tmp." + std::to_string(getpid());
    auto fail = [&](const std::string& what) {
        for (auto& d : done) std::remove(d.first.c_str());
        throw BadInput{what};
    };
    std::vector<std::pair<std::string, const std::string*>> in_place;
    for (const auto& f : files) {
        struct stat st;
        if (stat(f.first.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
            in_place.emplace_back(f.first, &f.second);
            continue;
        }
        const std::string tmp = f.first + suffix;
        bool opened = false;
        const int err = write_file(tmp, f.second, &opened);
        if (opened) done.emplace_back(tmp, f.first);
        if (err)
            fail(f.first + ": error: " + (opened ? "writing failed: " : "cannot write: ") +
                 std::strerror(err));
    }
    bool opened = false;
    for (const auto& f : in_place)
        if (const int err = write_file(f.first, *f.second, &opened))
            fail(f.first + ": error: writing failed: " + std::strerror(err));
    for (const auto& d : done)
        if (std::rename(d.first.c_str(), d.second.c_str()) != 0)
            fail(d.second + ": error: cannot rename the finished file into place");
}

std::vector<std::string> case_files(const std::string& dir)
{
    std::vector<std::string> names;
    DIR* d = opendir(dir.c_str());
    if (!d) return names;
    while (const dirent* e = readdir(d)) {
        const std::string name = e->d_name;
        std::size_t k = 4;
        while (k < name.size() && name[k] >= '0' && name[k] <= '9') ++k;
        if (name.compare(0, 4, "case") != 0 || k == 4 || k >= name.size() || name[k] != '_')
            continue;
        names.push_back(name);
    }
    closedir(d);
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace mistflut
