#pragma once

// `splkit ahp FILE [--json OUT]`: one AHP decision (SPEC.md 7.1) from a YAML file, worked through and
// printed step by step: the task nature's weights and CR, each criterion's option matrix and option
// weights, the score matrix, the fitness of every option and the winner. For checking a task nature
// before it goes into a scenario, and for seeing why an auction picked the robot it picked.
//
// The file (config/ahp/ has examples):
//   task: reach                        # optional, default the file name; used in messages
//   criteria: [time, energy, distance]
//   criteria_matrix:                   # a_jk > 1: criterion j matters more than k
//     - [1, 5, 9]
//     - [1/5, 1, 3]                    # numbers, or fractions such as 1/5 (quoted or not)
//     - [1/9, 1/3, 1]
//   options: [A, B, C]
//   costs:                             # one cost per criterion, lower is better;
//     A: [12, 3, 1]                    # "missing" or null: the option cannot estimate it
//     ...
//   # or, instead of costs, judgements written directly, one n x n matrix per criterion:
//   # option_matrices: {time: [[1, 1/3, 1/9], ...], energy: ..., distance: ...}
//   ratio_mode: lookup                 # or exact (costs only)
//   weights: column-mean               # or eigenvector
//   max_cr: 0.1                        # a criteria matrix with a higher CR is rejected
// A file gives either costs or option_matrices, for all criteria.

#include <iosfwd>
#include <string>

namespace splkit {

// Reads FILE, prints the report to out and, if jsonOut is not empty, writes the results there as JSON
// (only when the decision succeeds). Returns 0 on success; 1 with a message on err for an unreadable or
// malformed file ("FILE:LINE:COLUMN: ..." wherever the problem has a place in the file), an inconsistent
// criteria matrix ("... criteria matrix is inconsistent: CR = 0.253 > 0.1") or an unwritable jsonOut.
int runAhp(const std::string& file, const std::string& jsonOut, std::ostream& out, std::ostream& err);

}  // namespace splkit
