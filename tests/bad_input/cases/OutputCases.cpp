// Output: a failed run or a failed write leaves no file, and says so; a folder holding an earlier run does
// not end up mixing two runs.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

BadInput outputCase(std::string name, std::vector<std::string> args, std::vector<std::string> mentions,
                    std::vector<std::string> absent = {}) {
  BadInput c = refused(std::move(name), "output", std::move(args), std::move(mentions));
  c.absent = std::move(absent);
  return c;
}

}  // namespace

Cases outputCases() {
  const std::string image = "{dir}/" + std::string(kCameraImage);
  const std::string ahp = "{config}/ahp/worked_example.yaml";
  const std::vector<std::string> shortRun = {"sim", "--quiet", "--duration", "0.1"};
  auto sim = [&](std::vector<std::string> more) {
    std::vector<std::string> args = shortRun;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  Cases out = {
      outputCase("ahp_json_full_disk", {"ahp", ahp, "--json", "/dev/full"}, {"/dev/full"}),
      outputCase("ahp_json_missing_folder", {"ahp", ahp, "--json", "{dir}/no/w.json"}, {"{dir}/no/w.json"}),
      outputCase("ahp_json_is_a_folder", {"ahp", ahp, "--json", "{dir}"}, {"folder"}),
      outputCase("vision_json_full_disk", {"vision", image, "--json", "/dev/full"}, {"/dev/full"}),
      outputCase("vision_annotate_unknown_format", {"vision", image, "--annotate", "{dir}/a.xyz"}, {"a.xyz"},
                 {"a.xyz"}),
      outputCase("vision_annotate_missing_folder", {"vision", image, "--annotate", "{dir}/no/a.png"},
                 {"{dir}/no/a.png"}),
      outputCase("render_missing_folder", {"render", "{dir}/no/r.png"}, {"{dir}/no/r.png"}),
      outputCase("render_no_extension", {"render", "{dir}/r"}, {"{dir}/r"}, {"r"}),
      outputCase("render_full_disk_raw", {"render", "/dev/full"}, {"/dev/full"}),
      outputCase("bench_json_full_disk", {"bench", "memory", "--quick", "--json", "/dev/full"},
                 {"/dev/full"}),
      outputCase("sim_out_is_a_file", sim({"--out", "{dir}/taken"}), {"{dir}/taken"}),
      outputCase("sim_out_full_disk", sim({"--out", "/dev/full"}), {"/dev/full"}),
      outputCase("sim_out_under_a_file", sim({"--out", "{dir}/taken/run"}), {"{dir}/taken"}),
      outputCase("sim_failed_run_writes_nothing", sim({"--scenario", "{dir}/bad.yaml", "--out", "{dir}/run"}),
                 {"bad.yaml"}, {"run/summary.json"}),
      outputCase("sim_invalid_utf8_name_writes_nothing",
                 sim({"--scenario", "{dir}/utf8.yaml", "--out", "{dir}/run"}), {"utf8.yaml"},
                 {"run/summary.json"}),
  };
  for (BadInput& c : out) {
    if (c.name.find("sim_out_is_a_file") != std::string::npos ||
        c.name.find("under_a_file") != std::string::npos)
      c.files = {{"taken", "x"}};
    if (c.name.find("failed_run") != std::string::npos)
      c.files = {{"bad.yaml", scenarioText("events: [{at: 1, robot: 9, fall: front}]\n")}};
    if (c.name.find("invalid_utf8") != std::string::npos) c.files = {{"utf8.yaml", "name: caf\xc3\x28\n"}};
  }
  // A folder holding an earlier run: its files go, files it did not write stay, the user is told.
  BadInput again = outputCase("sim_out_replaces_earlier_run", sim({"--out", "{dir}/run"}), {"replaced"},
                              {"run/old_plot.png"});
  again.expect = Expect::Accepted;
  again.files = {{"run/summary.json",
                  "{\"scenario\": \"stand\", \"log_digest\": \"0123456789abcdef\", \"files\": "
                  "[\"summary.json\", \"old_plot.png\"]}\n"},
                 {"run/old_plot.png", "old"},
                 {"run/notes.txt", "mine"}};
  again.present = {"run/notes.txt", "run/summary.json"};
  out.push_back(again);
  return out;
}

}  // namespace splkit::badinput
