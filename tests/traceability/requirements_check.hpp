// The link checker of docs/requirements.json (docs/tool-qualification.md, "How the links are
// checked"): every requirement has a test, and every test, symbol, proof obligation and campaign
// core it names exists.
#ifndef IMSMC_TESTS_TRACEABILITY_REQUIREMENTS_CHECK_HPP
#define IMSMC_TESTS_TRACEABILITY_REQUIREMENTS_CHECK_HPP

#include <set>
#include <string>
#include <vector>

#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::test {

/// One source file of the tree, as lines with their `//` comments cut off.
struct SourceFile {
  std::string path;  ///< relative to the repository root
  std::vector<std::string> lines;
};

/// The C++ sources of reference/, production/, proofs/ and oracle/ (.hpp, .h, .cc).
std::vector<SourceFile> load_sources(const std::string& repo);

/// Whether the qualified name resolves to a declaration. The rule: the leading components that
/// are namespaces (imsmc, then at most one of reference, production, proofs, oracle, then
/// optionally internal) select the files of that layer's directory that open that namespace
/// (`namespace imsmc::reference {`, `namespace imsmc {`, `namespace internal {`); the next
/// component must be declared in one of those files (struct, class, union or enum, a `using`
/// alias, a function, or a variable with a storage keyword) and a further component (a member)
/// must be declared in the same file. A mention in a comment, a call or an assignment is not a
/// declaration.
bool symbol_declared(const std::vector<SourceFile>& sources, const std::string& qualified_name);

/// What exists: CTest test names, proof obligation ids, campaign cores, equation tags.
struct LinkTargets {
  std::set<std::string> tests;
  std::set<std::string> unbuilt_test_targets;  ///< CTest placeholders `<target>_NOT_BUILT`
  std::set<std::string> obligations;
  std::set<std::string> cores;
  std::set<std::string> equation_tags;  ///< heading tags of docs/equations.md
};

/// The test names of `ctest --show-only=json-v1` output.
void add_ctest_names(const oracle::Json& ctest_json, LinkTargets& targets);

/// The tags ("[P1 (39)]") of the headings of docs/equations.md.
std::set<std::string> equation_heading_tags(const std::string& equations_md);

/// Every problem of a requirements document (empty: all links resolve), one line each, naming
/// the requirement and the link.
std::vector<std::string> check_requirements(const oracle::Json& document, const LinkTargets& targets,
                                            const std::vector<SourceFile>& sources);

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_TRACEABILITY_REQUIREMENTS_CHECK_HPP
