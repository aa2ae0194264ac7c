// SPDX-License-Identifier: MIT
// A run's outputs are one set: everything a lesson or the report writes goes first into a
// staging folder beside its final place, and the whole set is swapped in only once the run is
// complete, so an interrupted or failed run (SIGINT, SIGTERM, SIGKILL, a failed step, a full
// disk) leaves the previous complete set as it was. Content (JSON, gnuplot scripts, narration)
// names the final paths; the writers ask staged_path() where to put the bytes now.
//
// An entry of the set is a final path: a folder (a lesson's --output, the report's report/ and
// lesson folders) or a file (--json, the report's narrations). Its staged copy lives in
// PARENT/.robomech-PID-N.staging/NAME, in the same folder as the entry so that the swap is a
// rename. A folder entry is replaced whole (one atomic exchange) only while it holds nothing
// but what earlier runs listed in its .robomech-outputs file (written by every commit): into a
// folder with anything else in it (the user's own files, the current folder, an output folder
// older than the lists) the run's files and folders are moved one by one at the commit, and
// nothing else there is touched. A staging folder or a temporary of a process that no longer
// runs (a SIGKILL leaves them by necessity) is removed by the next run that stages into the
// same folder. docs/bad-input.md.
#pragma once

#include <string>

namespace robomech {

enum class OutputKind { Folder, File };

// The file every committed folder holds: the relative paths of the files and folders of the
// run that wrote it, one per line.
inline constexpr const char* kOutputListName = ".robomech-outputs";

// Why the existing folder `folder` may not be replaced whole: the first file or folder in it
// (relative) that no robomech run listed, or "." when it is the current folder (or the current
// folder's path below it when it holds it). Empty when it may be: a missing or empty folder, or
// one of listed files only (stale staging folders and temporaries of dead processes, and
// subfolders with lists of their own, count as listed).
std::string find_entry_not_from_a_run(const std::string& folder);

// Removes, from `folder`, the staging folders and temporaries (.robomech-PID-N.staging,
// .robomech-PID-N.tmp) of processes that no longer run. Leaves everything else alone.
void remove_stale_outputs_in(const std::string& folder);

// Makes `final_path` an entry of this run's set: from now on a path at or under it is written
// under its staged copy (a folder entry's copy is created, empty). Checks a folder entry with
// check_folder_may_be_replaced, and cleans its folder with remove_stale_outputs_in. A path
// already inside an entry is left as it is.
void stage_output(const std::string& final_path, OutputKind kind, const std::string& what);

// The same for a run staged by its caller (the report for its lessons): the entry is written
// to `staging_folder`/NAME and never swapped in by this process, the caller commits it.
void stage_output_in(const std::string& final_path, OutputKind kind,
                     const std::string& staging_folder);

// The staging folder that holds the entries whose final paths are in `parent_folder` (it must
// have been made by stage_output): for a caller that stages a program it runs.
std::string staging_folder_for(const std::string& parent_folder);

// Where a file named `path` (a final path) is written now: its staged copy when it lies at or
// under an entry, else `path` itself.
std::string staged_path(const std::string& path);

// Swaps every entry in (a folder gets its .robomech-outputs list), the previous ones out, and
// removes the staging folders. An entry staged but never written removes the previous one: the
// new set replaces the old whole. SIGINT and SIGTERM wait until it is done; concurrent runs
// commit one after another (a lock on each entry's folder), the last one wins. Throws InputError
// when a rename fails.
void commit_output_set();

// Removes the staging folders and forgets the entries: the previous set stays as it was.
void discard_output_set();

// For a SIGINT or SIGTERM handler (async-signal-safe): removes every staging folder this process
// made. True once commit_output_set has swapped a set in.
void remove_output_staging_for_signal();
bool output_set_was_committed();

// Removes `path` and, when it is a folder, everything under it, without following symbolic
// links. Async-signal-safe (no allocation), for handlers; used for every removal here.
void remove_tree(const char* path);

}  // namespace robomech
