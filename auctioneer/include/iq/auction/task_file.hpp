#pragma once
/// @file
/// The tasks file of the auctioneer (`--tasks TASKS.yaml`): the tasks Algorithm 11 announces.
///
/// @code{.yaml}
/// tasks:
///   - id: t1                  # unique; letters, digits, '_', '-', '.'
///     type: goto              # task type Y_t of F(Q_c, Y_t) (Sec. 6.1.1)
///     ms_class: goto-relative # the MS class robots activate for it
///     reward: 100.0           # > 0
///     goal: [4.0, 2.0]        # optional, default [0, 0]
///     target: goal            # optional entity the task refers to
///     dependencies: [t0]      # optional: announced only after these tasks are DONE
///     ims_reward: 40.0        # optional: reward of its IMS tasks (Sec. 6.1.2), default reward / 2
/// @endcode
///
/// Keys starting with `_` are comments; any other unknown key is an error.

#include <string>
#include <vector>

namespace iq::auction {

/// One task of the file.
struct TaskSpec {
  std::string id;
  std::string type;
  std::string ms_class;
  double reward{0.0};
  double goal_x{0.0};
  double goal_y{0.0};
  std::string target;
  std::vector<std::string> dependencies;  ///< precedence order (partial-order plan)
  double ims_reward{0.0};
  int line{0};  ///< 1-based line of the task in its file
};

/// Reads and checks a tasks file (through the shared reader, iq/yaml/reader.hpp). Throws
/// yaml::Error (a std::runtime_error) whose message is "FILE:LINE: problem" for syntax errors,
/// unknown keys, missing or bad fields, duplicate ids, unknown or cyclic dependencies, and
/// "FILE: cannot open the file" when the file cannot be read.
/// O(|tasks| + |dependencies|).
std::vector<TaskSpec> LoadTasks(const std::string& path);

}  // namespace iq::auction
