// Every reader against every kind of file that is not what it expects: missing, a folder, a device, a
// pipe, links that lead nowhere, empty, oversized, binary garbage.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

struct Reader {
  std::string name;
  std::string extension;
  std::vector<std::string> before, after;  // the command line around the file's path
};

struct FileKind {
  std::string name;
  std::string reason;  // what stderr must say, "" for the path only
  // Makes the input and returns its path; `base` is the path the case may create.
  std::function<std::string(const std::string& base)> make;
  bool pathIsFixed = false;  // a device: the path is the device's own
};

std::vector<Reader> readers() {
  return {{"sim", ".yaml", {"sim", "--scenario"}, {"--quiet", "--duration", "0.1"}},
          {"vision", ".png", {"vision"}, {}},
          {"vision_raw", ".yuv", {"vision"}, {"--size", "640x480"}},
          {"vision_annotations", ".json", {"vision", "{dir}", "--annotations"}, {}},
          {"ahp", ".yaml", {"ahp"}, {}},
          {"gc", ".bin", {"gc", "decode"}, {}}};
}

std::vector<FileKind> fileKinds() {
  auto device = [](std::string name, std::string path, std::string reason) {
    return FileKind{std::move(name), std::move(reason), [path](const std::string&) { return path; }, true};
  };
  auto made = [](std::string name, std::string reason, std::function<void(const std::string&)> make) {
    return FileKind{std::move(name), std::move(reason), [make](const std::string& base) {
                      make(base);
                      return base;
                    }};
  };
  return {
      made("missing", "no such file", [](const std::string&) {}),
      made("folder", "is a folder", [](const std::string& p) { makeFolder(p); }),
      device("dev_zero", "/dev/zero", "character device"),
      device("dev_null", "/dev/null", "character device"),
      device("dev_urandom", "/dev/urandom", "character device"),
      made("fifo", "pipe", [](const std::string& p) { makeFifo(p); }),
      made("dangling_link", "no such file", [](const std::string& p) { makeSymlink(p + ".nowhere", p); }),
      made("link_loop", "symbolic links",
           [](const std::string& p) {
             makeSymlink(p + ".b", p);
             makeSymlink(p, p + ".b");
           }),
      made("link_to_dev_zero", "character device", [](const std::string& p) { makeSymlink("/dev/zero", p); }),
      FileKind{"parent_is_file", "not a folder",
               [](const std::string& base) {
                 writeBytes(base + ".file", "x");
                 return base + ".file/inside";
               }},
      FileKind{"name_too_long", "too long",
               [](const std::string& base) { return base + std::string(300, 'n'); }},
      made("empty", "", [](const std::string& p) { writeBytes(p, ""); }),
      made("oversized", "limit", [](const std::string& p) { makeSparseFile(p, 300u << 20); }),
      made("random_bytes", "", [](const std::string& p) { writeBytes(p, randomBytes(4096, 7)); }),
      made("nul_bytes", "", [](const std::string& p) { writeBytes(p, std::string(1024, '\0')); }),
      made("invalid_utf8", "", [](const std::string& p) { writeBytes(p, "name: \xff\xfe\xc3\x28 bad\n"); }),
      made("yaml_list", "", [](const std::string& p) { writeBytes(p, "- 1\n- 2\n"); }),
      made("yaml_scalar", "", [](const std::string& p) { writeBytes(p, "just words\n"); }),
      made("comments_only", "", [](const std::string& p) { writeBytes(p, "# nothing here\n"); }),
  };
}

}  // namespace

Cases fileCases() {
  Cases out;
  for (const Reader& reader : readers()) {
    for (const FileKind& kind : fileKinds()) {
      // The path the case will have, known now for the command line: devices keep theirs.
      const std::string base = "{dir}/input" + reader.extension;
      std::string path = kind.pathIsFixed ? kind.make("") : base;
      if (kind.name == "parent_is_file") path = base + ".file/inside";
      if (kind.name == "name_too_long") path = base + std::string(300, 'n');
      std::vector<std::string> args = reader.before;
      args.push_back(path);
      args.insert(args.end(), reader.after.begin(), reader.after.end());
      std::vector<std::string> mentions;
      if (kind.name != "name_too_long") mentions.push_back(path);
      // A raw image has an exact size rather than a limit: the message gives both sizes.
      if (!kind.reason.empty())
        mentions.push_back(reader.name == "vision_raw" && kind.name == "oversized" ? "614400" : kind.reason);
      BadInput c = refused(reader.name + "_" + kind.name, "files", args, mentions);
      if (!kind.pathIsFixed) {
        c.prepare = [make = kind.make, ext = reader.extension](const std::string& dir) {
          make(dir + "/input" + ext);
        };
      }
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace splkit::badinput
