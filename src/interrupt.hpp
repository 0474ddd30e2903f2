// A run stopped by SIGTERM or SIGINT (a batch system's time limit, ^C) before
// its outputs are in place: the --csv and --plot directories the run created
// itself are removed again, each only if it is still empty (rmdir), innermost
// first, and the signal then ends the process as it would have (its default
// action, so the parent sees the same signal status). Directories that
// existed before the run are never touched; a signal the process ignores
// (nohup) stays ignored.
#pragma once

#include <string>
#include <vector>

namespace mistflut {

// From now on a SIGTERM or SIGINT removes the directories of made (outermost
// first, as make_output_dir lists them) before ending the process. Replaces
// an earlier call's list; the earlier handlers are kept to be restored.
void remove_dirs_on_stop(const std::vector<std::string>& made);

// The outputs are in place (or the directories removed): the handlers before
// remove_dirs_on_stop are restored. Harmless without a remove_dirs_on_stop.
void keep_dirs_on_stop();

}  // namespace mistflut
