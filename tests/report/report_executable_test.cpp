// SPDX-License-Identifier: MIT
// robomech_report run as an instructor and a student run it: the report from an empty output
// folder, its page in headless Chromium (no console errors, every figure decoded, the summary
// green on the screenshot), --robot on another robot, --check on the example answers, and the
// exit code 2 with file, line and field on bad input.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/units.hpp"
#include "render/image.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kReport = ROBOMECH_REPORT_EXE;
const std::string kChromium = ROBOMECH_CHROMIUM;
const std::string kExampleAnswers =
    std::string(ROBOMECH_SOURCE_DIR) + "/robots/example-answers.yaml";

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t count = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++count;
    return count;
}

// Every src="..." and href="..." of the page that is a local file (not #anchor, not data:).
std::vector<std::string> local_links(const std::string& html) {
    static const std::regex kLink("(src|href)=\"([^\"]*)\"");
    std::vector<std::string> links;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), kLink);
         it != std::sregex_iterator(); ++it) {
        const std::string target = (*it)[2];
        if (target.empty() || target[0] == '#' || target.rfind("data:", 0) == 0) continue;
        links.push_back(target);
    }
    return links;
}

std::vector<std::string> media_sources(const std::string& html) {
    static const std::regex kSource("<(img|video)[^>]* src=\"([^\"]*)\"");
    std::vector<std::string> sources;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), kSource);
         it != std::sregex_iterator(); ++it)
        sources.push_back((*it)[2]);
    return sources;
}

// A picture is blank when one colour covers (nearly) all of it.
bool is_blank(const Image& image) {
    std::map<std::array<std::uint8_t, 3>, int> counts;
    for (int r = 0; r < image.height; r += 2)
        for (int c = 0; c < image.width; c += 2) ++counts[image.pixel(c, r)];
    int largest = 0, total = 0;
    for (const auto& [colour, n] : counts) largest = std::max(largest, n), total += n;
    return counts.size() < 8 || largest > 0.995 * total;
}

std::size_t count_pixels_near(const Image& image, std::array<int, 3> colour, int tolerance) {
    std::size_t count = 0;
    for (int r = 0; r < image.height; ++r)
        for (int c = 0; c < image.width; ++c) {
            const auto p = image.pixel(c, r);
            bool near = true;
            for (int k = 0; k < 3; ++k) near = near && std::abs(int(p[k]) - colour[k]) <= tolerance;
            count += near ? 1 : 0;
        }
    return count;
}

// Headless Chromium on a local page, as root, offline, with a new empty profile.
test::ProgramResult run_chromium(const fs::path& page, const std::vector<std::string>& extra) {
    const std::string profile = test::make_temporary_folder("chromium-profile");
    std::vector<std::string> arguments = {"--headless",
                                          "--no-sandbox",
                                          "--disable-gpu",
                                          "--disable-quic",
                                          "--no-first-run",
                                          "--disable-background-networking",
                                          "--disable-component-update",
                                          "--disable-sync",
                                          "--user-data-dir=" + profile,
                                          "--enable-logging=stderr",
                                          "--v=0"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    arguments.push_back("file://" + page.string());
    const test::ProgramResult result = test::run_program(kChromium, arguments);
    fs::remove_all(profile);
    return result;
}

// The console messages Chromium logged for the page (its own D-Bus noise is not one).
std::vector<std::string> console_messages(const std::string& log) {
    std::vector<std::string> messages;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line))
        if (line.find(":CONSOLE") != std::string::npos) messages.push_back(line);
    return messages;
}

struct ProbeResult {
    bool found = false;
    int images = 0, broken = 0, videos = 0, unready = 0;
    std::string text;
};

// What the probe script wrote into the dumped DOM.
ProbeResult read_probe(const std::string& dom) {
    ProbeResult probe;
    std::smatch found;
    static const std::regex kProbe(
        "PROBE images=(\\d+) broken=(\\d+) videos=(\\d+) unready=(\\d+)([^E]*)END");
    if (!std::regex_search(dom, found, kProbe)) return probe;
    probe.found = true;
    probe.images = std::stoi(found[1]);
    probe.broken = std::stoi(found[2]);
    probe.videos = std::stoi(found[3]);
    probe.unready = std::stoi(found[4]);
    probe.text = found[0];
    return probe;
}

// The page with a script that reports, once everything has loaded, how many images and videos
// did not decode. Written beside the page, so its relative links hold; the page itself has no
// script.
fs::path write_probe_page(const fs::path& index) {
    std::string html = read_text(index);
    const std::string probe = R"(<script>
window.addEventListener('load', function () {
  var images = Array.from(document.images), videos = Array.from(document.querySelectorAll('video'));
  var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
  function report() {
    var unready = videos.filter(function (v) { return v.readyState < 1; });
    var out = document.createElement('pre');
    out.id = 'probe';
    out.textContent = 'PROBE images=' + images.length + ' broken=' + broken.length +
      ' videos=' + videos.length + ' unready=' + unready.length +
      ' ' + broken.map(function (i) { return i.getAttribute('src'); }).join(' ') + ' END';
    document.body.appendChild(out);
  }
  setTimeout(report, 1500);
});
</script>
)";
    html.replace(html.rfind("</body>"), 7, probe + "</body>");
    const fs::path page = index.parent_path() / "probe.html";
    std::ofstream(page, std::ios::binary) << html;
    return page;
}

}  // namespace

TEST_CASE("report executable: the report builds from an empty output folder, all green") {
    const fs::path folder = test::make_temporary_folder("report");
    const fs::path output = folder / "out";  // does not exist yet
    const auto result = test::run_program(kReport, {"--output", output.string(), "--no-figures"});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK_THAT(result.out, Contains("cross-checks pass in 7 lessons"));
    const fs::path index = output / "report" / "index.html";
    REQUIRE(fs::exists(index));
    const std::string html = read_text(index);
    // The summary comes first, then one section per lesson.
    const std::size_t summary = html.find("<h2>Verification summary</h2>");
    const std::size_t first_lesson = html.find("<section id=\"lesson01_dh_frames\">");
    CHECK(summary != std::string::npos);
    CHECK(first_lesson != std::string::npos);
    CHECK(summary < first_lesson);
    CHECK(count_of(html, "<section id=\"lesson0") == 7);
    CHECK_THAT(html, Contains("banner pass"));
    CHECK(count_of(html, ">FAIL<") == 0);
    // One summary row per cross-check of every lesson's JSON, each marked pass.
    std::size_t checks = 0;
    for (const auto& entry : fs::directory_iterator(output)) {
        if (entry.path().extension() != ".json") continue;
        const auto document = nlohmann::json::parse(read_text(entry.path()));
        checks += document.at("cross_checks").size();
    }
    CHECK(checks > 40);
    CHECK(count_of(html, "<td class=\"pass\">pass</td>") == checks);
    // The tables the issue asks for.
    CHECK_THAT(html, Contains("The DH table") && Contains("The four solutions") &&
                         Contains("The Jacobian at q") && Contains("minimum time T_i") &&
                         Contains("The joint actions along the motion"));
    // Lesson 7's section says what it integrated: full payload, the motors' armature in.
    CHECK_THAT(html, Contains("<dt>payload ratio p</dt>") &&
                         Contains("<dt>motors&#39; armature</dt><dd>included</dd>"));
    for (const std::string& link : local_links(html)) {
        CAPTURE(link);
        CHECK(fs::exists(index.parent_path() / link));
    }
    fs::remove_all(folder);
}

TEST_CASE("report executable: the symbolic forms render as mathematics, offline, with KaTeX") {
    REQUIRE(fs::exists(kChromium));
    const fs::path folder = test::make_temporary_folder("report-math");
    const fs::path output = folder / "out";
    const auto result = test::run_program(kReport, {"--output", output.string(), "--no-figures"});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    const fs::path index = output / "report" / "index.html";
    const std::string html = read_text(index);
    const std::size_t forms = count_of(html, "<span class=\"math\"");
    CHECK(forms >= 8);  // lesson 1 alone has M01 ... M06 and M0t
    CHECK(fs::exists(output / "report" / "katex" / "katex.min.js"));
    // Offline: the page loads nothing from the network (a new profile, no proxy: a remote URL
    // would fail and log). After the load every .math element holds KaTeX's rendering.
    const auto loaded = run_chromium(index, {"--virtual-time-budget=20000", "--dump-dom"});
    INFO(loaded.err);
    CHECK(console_messages(loaded.err).empty());
    CHECK(count_of(loaded.out, "<span class=\"katex-display\"") == forms);
    CHECK(count_of(loaded.out, "katex-error") == 0);
    CHECK(loaded.out.find("$$") == std::string::npos);
    CHECK(html.find("http://") == std::string::npos);
    CHECK(html.find("https://") == std::string::npos);
    // A page of lesson 1's forms alone, photographed: KaTeX drew them (not blank, dark glyphs
    // on white over a good part of the page).
    const std::size_t begin = html.find("<h3>Symbolic forms</h3>");
    const std::size_t end = html.find("</section>", begin);
    REQUIRE(begin != std::string::npos);
    const std::string head = html.substr(0, html.find("<body>") + 6);
    const std::string script = html.substr(html.rfind("<script>"));
    const fs::path forms_page = index.parent_path() / "forms.html";
    std::ofstream(forms_page, std::ios::binary)
        << head << "<main>" << html.substr(begin, end - begin) << "</main>" << script;
    const fs::path shot = folder / "forms.png";
    run_chromium(forms_page, {"--window-size=1100,1500", "--hide-scrollbars",
                              "--virtual-time-budget=8000", "--screenshot=" + shot.string()});
    REQUIRE(fs::exists(shot));
    const Image screenshot = read_png(shot.string());
    CHECK_FALSE(is_blank(screenshot));
    CHECK(count_pixels_near(screenshot, {0x00, 0x00, 0x00}, 80) > 2000);  // the formulas' ink
    fs::remove_all(folder);
}

TEST_CASE(
    "report executable: with figures, the page loads in headless Chromium with every figure") {
    REQUIRE(fs::exists(kChromium));  // Debian's chromium, installed by scripts/setup.sh
    const fs::path folder = test::make_temporary_folder("report-figures");
    const fs::path output = folder / "out";
    const auto result = test::run_program(kReport, {"--output", output.string()});
    INFO(result.out << result.err);
    REQUIRE(result.exit_code == 0);
    const fs::path index = output / "report" / "index.html";
    const std::string html = read_text(index);

    // Every picture the page shows is on disk, inside the report folder, and not blank.
    const std::vector<std::string> sources = media_sources(html);
    CHECK(sources.size() >= 7);  // at least one figure per lesson
    std::set<std::string> lessons_with_figures;
    int videos = 0;
    for (const std::string& source : sources) {
        CAPTURE(source);
        const fs::path file = index.parent_path() / source;
        REQUIRE(fs::exists(file));
        CHECK(source.rfind("media/", 0) == 0);
        lessons_with_figures.insert(source.substr(6, source.find('/', 6) - 6));
        const std::string extension = file.extension().string();
        const std::string bytes = read_text(file);
        if (extension == ".png") {
            CHECK_FALSE(is_blank(read_png(file.string())));
        } else if (extension == ".svg") {
            CHECK_THAT(bytes, Contains("<svg") && (Contains("<path") || Contains("<polyline")));
        } else if (extension == ".gif") {
            CHECK(bytes.rfind("GIF8", 0) == 0);
        } else if (extension == ".mp4") {
            ++videos;
            CHECK(bytes.size() > 1000);
            CHECK(bytes.substr(4, 4) == "ftyp");
        }
    }
    CHECK(lessons_with_figures.size() == 7);
    for (const std::string& link : local_links(html)) {
        CAPTURE(link);
        CHECK(fs::exists(index.parent_path() / link));
    }

    // The detectors work: a page with a broken picture and a console message shows both.
    const fs::path broken = folder / "broken" / "index.html";
    fs::create_directories(broken.parent_path());
    std::ofstream(broken) << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>x</title>"
                             "<link rel=\"icon\" href=\"data:,\"></head><body>"
                             "<img src=\"missing.png\" alt=\"\"><img src=\"data:,\" alt=\"\">"
                             "<script>console.error('planted');</script></body></html>";
    const auto broken_run =
        run_chromium(write_probe_page(broken), {"--virtual-time-budget=10000", "--dump-dom"});
    CHECK(console_messages(broken_run.err).size() == 1);
    const ProbeResult broken_probe = read_probe(broken_run.out);
    CHECK(broken_probe.found);
    CHECK(broken_probe.images == 2);
    CHECK(broken_probe.broken == 2);

    // The page: no console message, every image decoded, every video's metadata read.
    const auto loaded =
        run_chromium(write_probe_page(index), {"--virtual-time-budget=20000", "--dump-dom"});
    INFO(loaded.err);
    CHECK(console_messages(loaded.err).empty());
    const ProbeResult probe = read_probe(loaded.out);
    REQUIRE(probe.found);
    CAPTURE(probe.text);
    CHECK(probe.images + probe.videos == static_cast<int>(sources.size()));
    CHECK(probe.broken == 0);
    CHECK(probe.videos == videos);
    CHECK(probe.unready == 0);

    // The screenshot an instructor sees first: rendered, with the green summary banner.
    const fs::path shot = folder / "shot.png";
    run_chromium(index,
                 {"--window-size=1280,1600", "--hide-scrollbars", "--screenshot=" + shot.string()});
    REQUIRE(fs::exists(shot));
    const Image screenshot = read_png(shot.string());
    CHECK_FALSE(is_blank(screenshot));
    CHECK(count_pixels_near(screenshot, {0xe6, 0xf4, 0xea}, 3) > 20000);  // the pass banner
    CHECK(count_pixels_near(screenshot, {0xfc, 0xe8, 0xe6}, 3) == 0);     // no fail colour
    fs::remove_all(folder);
}

TEST_CASE("report executable: --robot runs the report on another robot, with numerical IK") {
    const fs::path folder = test::make_temporary_folder("report-robot");
    const auto result = test::run_program(
        kReport, {"--output", folder.string(), "--no-figures", "--robot",
                  std::string(ROBOMECH_SOURCE_DIR) + "/robots/planar_3r_standard.yaml"});
    INFO(result.out << result.err);
    // Exit 1 while a lesson cannot be given this robot's goal (docs/report.md), 0 once all can.
    CHECK((result.exit_code == 0 || result.exit_code == 1));
    const std::string html = read_text(folder / "report" / "index.html");
    CHECK_THAT(html, Contains("robot &#39;planar_3r") || Contains("robot 'planar_3r"));
    CHECK_THAT(html, Contains("Paul&#39;s closed form does not apply to this robot"));
    CHECK_THAT(html, Contains("The numerical solution"));
    // Lesson 2's several-starts search, its count as a heading over its table.
    CHECK_THAT(html, Contains("<h3>Several starts: ") && Contains("distinct solution"));
    CHECK_THAT(html, Contains("This is not the course robot"));
    for (const char* lesson :
         {"lesson01_dh_frames", "lesson02_inverse_kinematics", "lesson03_velocity",
          "lesson04_acceleration", "lesson05_trajectory", "lesson06_inverse_dynamics"}) {
        CAPTURE(lesson);
        CHECK_THAT(result.out, Contains(std::string(lesson) + " ok"));
    }
    fs::remove_all(folder);
}

TEST_CASE("report executable: --check marks the example's planted wrong answer, exit 1") {
    const auto result = test::run_program(kReport, {"--check", kExampleAnswers});
    INFO(result.out << result.err);
    CHECK(result.exit_code == 1);
    CHECK_THAT(result.out, Contains("WRONG  Exercise 5"));
    CHECK_THAT(result.out, Contains("correct 1.5 s"));
    CHECK_THAT(result.out, Contains("RIGHT  Exercise 1") && Contains("RIGHT  Exercise 3") &&
                               Contains("RIGHT  Exercise 7"));
    CHECK_THAT(result.out, Contains("6 of 7 answers right."));

    // The same file without the planted mistake: all right, exit 0.
    const fs::path folder = test::make_temporary_folder("answers-right");
    std::string text = read_text(kExampleAnswers);
    text.replace(text.find("T: 1.4142"), 9, "T: 1.5");
    std::ofstream(folder / "right.yaml") << text;
    const auto right = test::run_program(kReport, {"--check", (folder / "right.yaml").string()});
    INFO(right.out << right.err);
    CHECK(right.exit_code == 0);
    CHECK_THAT(right.out, Contains("7 of 7 answers right."));
    fs::remove_all(folder);
}

TEST_CASE(
    "report executable: --check on the PUMA 560 marks closed-form IK answers right and wrong") {
    // The goal the configuration q reaches; right: q itself and its wrist flipped
    // (q4 + 180°, -q5, q6 + 180°), both among the spherical-wrist closed form's eight; wrong: q
    // with the base turned 5° further, which reaches another pose.
    const std::string puma = std::string(ROBOMECH_SOURCE_DIR) + "/robots/puma560.yaml";
    const Robot robot = load_robot(puma);
    const std::vector<double> q_degrees = {30, 40, -160, -20, 35, 50};
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = q_degrees[i] * kPi / 180;
    const Eigen::Matrix4d goal = compute_forward_kinematics(robot, q).M_0_t.to_matrix();
    std::ostringstream text;
    text.precision(17);
    const auto write_ik_answer = [&](const std::string& name,
                                     const std::vector<std::vector<double>>& solutions) {
        text << "  - name: \"" << name << "\"\n    kind: inverse_kinematics\n    goal:\n"
             << "      matrix:\n";
        for (int r = 0; r < 4; ++r)
            text << "        - [" << goal(r, 0) << ", " << goal(r, 1) << ", " << goal(r, 2) << ", "
                 << goal(r, 3) << "]\n";
        text << "    q_current: [0, 45, -180, 0, 45, 0]\n    solutions:\n";
        for (const auto& row : solutions)
            text << "      - [" << row[0] << ", " << row[1] << ", " << row[2] << ", " << row[3]
                 << ", " << row[4] << ", " << row[5] << "]\n";
    };
    text << "answers:\n";
    write_ik_answer("PUMA right", {q_degrees, {30, 40, -160, 160, -35, 230}});
    write_ik_answer("PUMA wrong", {{35, 40, -160, -20, 35, 50}});
    const fs::path folder = test::make_temporary_folder("answers-puma");
    std::ofstream(folder / "puma.yaml") << text.str();
    const auto result =
        test::run_program(kReport, {"--check", (folder / "puma.yaml").string(), "--robot", puma});
    INFO(text.str() << result.out << result.err);
    CHECK(result.exit_code == 1);
    CHECK_THAT(result.out, Contains("RIGHT  PUMA right"));
    CHECK_THAT(result.out, Contains("WRONG  PUMA wrong"));
    CHECK_THAT(result.out, Contains("1 of 2 answers right."));
    fs::remove_all(folder);
}

TEST_CASE("report executable: bad input exits with 2 and names the file, line and field") {
    const fs::path folder = test::make_temporary_folder("answers-bad");
    const auto check_file = [&](const std::string& name, const std::string& text) {
        const fs::path path = folder / name;
        std::ofstream(path) << text;
        return test::run_program(kReport, {"--check", path.string()});
    };
    const auto missing = test::run_program(kReport, {"--check", (folder / "none.yaml").string()});
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.err, Contains((folder / "none.yaml").string()));

    const auto malformed = check_file("malformed.yaml", "answers:\n  - kind: pose\n    q: [1, 2\n");
    CHECK(malformed.exit_code == 2);
    CHECK_THAT(malformed.err, Contains("malformed.yaml:") && Contains("not valid YAML"));

    const auto kind = check_file("kind.yaml", "answers:\n  - kind: torque\n");
    CHECK(kind.exit_code == 2);
    CHECK_THAT(kind.err, Contains("kind.yaml:2: field 'answers[0].kind'"));

    const auto size = check_file("size.yaml",
                                 "answers:\n  - kind: pose\n    q: [0, 0.1, 0.1, 0, 0, 0]\n"
                                 "    frame: 6\n    M: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n");
    CHECK(size.exit_code == 2);
    CHECK_THAT(size.err, Contains("size.yaml:5: field 'answers[0].M'") && Contains("4x4"));

    const auto joints =
        check_file("joints.yaml",
                   "answers:\n  - kind: pose\n    q: [0, 0.1]\n"
                   "    frame: 6\n    M: [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n");
    CHECK(joints.exit_code == 2);
    CHECK_THAT(joints.err, Contains("joints.yaml:3: field 'answers[0].q': expected 6 values"));

    CHECK(test::run_program(kReport, {"--frobnicate"}).exit_code == 2);
    const auto robot = test::run_program(kReport, {"--robot", (folder / "no-robot.yaml").string(),
                                                   "--output", (folder / "out").string()});
    CHECK(robot.exit_code == 2);
    CHECK_THAT(robot.err, Contains("no-robot.yaml"));
    fs::remove_all(folder);
}

TEST_CASE("report executable: a URDF robot's --tip and --dh reach every lesson") {
    const fs::path folder = test::make_temporary_folder("report-urdf");
    const std::string arm = std::string(ROBOMECH_SOURCE_DIR) + "/robots/gallery_arm.urdf";
    const auto result =
        test::run_program(kReport, {"--output", folder.string(), "--no-figures", "--robot", arm,
                                    "--tip", "tool0", "--dh", "modified"});
    INFO(result.out << result.err);
    CHECK(result.exit_code == 0);
    // Each lesson read the chain in the modified convention the report was given.
    for (const char* lesson :
         {"lesson01_dh_frames", "lesson03_velocity", "lesson04_acceleration"}) {
        CAPTURE(lesson);
        CHECK_THAT(read_text(folder / (std::string(lesson) + ".txt")), Contains("modified DH"));
    }
    // A tip that is not a link is refused before any lesson runs; the options need a URDF.
    const auto no_tip = test::run_program(
        kReport, {"--output", folder.string(), "--no-figures", "--robot", arm, "--tip", "hand"});
    CHECK(no_tip.exit_code == 2);
    CHECK_THAT(no_tip.err, Contains("--tip 'hand': no link of that name"));
    const auto yaml = test::run_program(kReport, {"--no-figures", "--tip", "tool0"});
    CHECK(yaml.exit_code == 2);
    CHECK_THAT(yaml.err, Contains("apply to a URDF robot"));
    fs::remove_all(folder);
}
