// The files of a run: reading the decks, checking and creating the output
// directories, writing the outputs whole or not at all and never over an
// input deck. Every failure is bad input (exit 2): BadInput with its message.
#pragma once

#include <sys/types.h>

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace mistflut {

struct BadInput {
    std::string message;  // complete, "PATH: error: ..."
};

// The identity of an input deck: same device and inode is the same file,
// whatever hard or symbolic link names it.
struct InputFile {
    dev_t device = 0;
    ino_t inode = 0;
    std::string name;
};
using InputFiles = std::vector<InputFile>;

// The whole text of deck path ("-": in). The deck's identity is added to
// inputs (for "-", standard input's when it is a regular file).
std::string read_deck_text(const std::string& path, std::istream& in, InputFiles& inputs);

// Throws BadInput when output path exists and is the same file as an input.
void refuse_input(const std::string& path, const InputFiles& inputs);

// path with its directory resolved (realpath: links, "." and ".." followed),
// the file name kept; path itself when the directory cannot be resolved.
std::string resolved_path(const std::string& path);

// Throws BadInput unless the listing path's directory exists and is writable
// (a listing that is a device or FIFO is written in place: no check).
void check_listing_dir(const std::string& listing_path);

// Creates dir and its missing parents (mkdir -p), appending the directories
// it created to made, outermost first. Throws BadInput naming the option:
// "cannot create the directory: WHY" when dir or a parent cannot be made
// (a file in the way, no permission, /proc), "the directory is not
// writable: WHY" when dir exists but a file cannot be created in it (tried by
// creating and removing an empty file, so root's read-only mounts count).
void make_output_dir(const std::string& dir, const std::string& option,
                     std::vector<std::string>& made);

// Removes the directories of made, innermost first, those that are empty.
void remove_made_dirs(const std::vector<std::string>& made);

// Writes every file to "<path>.tmp.<pid>" and then renames them all; on any
// failure removes what it wrote and throws BadInput naming the path. A path
// that exists and is not a regular file (/dev/null, /dev/full, a FIFO) is
// written in place, after the temporaries and before the renames: renaming
// over it would replace the device (as root) and prove nothing.
void write_all(const std::map<std::string, std::string>& files);

// The names of the files in dir named like a case's output (caseNN_...), sorted (none when
// dir cannot be read).
std::vector<std::string> case_files(const std::string& dir);

}  // namespace mistflut
