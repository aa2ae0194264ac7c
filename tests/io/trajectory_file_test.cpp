// SPDX-License-Identifier: MIT
// Trajectory files: the .mat file read back with matio holds Q, Qd, Qdd, t and execution_time
// with identical numbers and MATLAB's shapes; the CSV parses back to the same doubles; a bad
// path is an InputError naming it, and no temporary file is left behind.
#include "io/trajectory_file.hpp"

#include <matio.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "math/input_error.hpp"
#include "support/run_program.hpp"
#include "trajectory/sampling.hpp"
#include "trajectory/synchronise.hpp"

using namespace robomech;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

SampledTrajectory example_samples(int nf) {
    Eigen::VectorXd q0(3), q1(3);
    q0 << -1.5707963267948966, 0.1, 0.4;
    q1 << 0.3, 0.85, 0.4;  // joint 3 rests
    const std::vector<JointLimits> limits = {
        {-3.2, 3.2, 1.5707963267948966, 3.141592653589793, 3.141592653589793},
        {0, 1, 0.5, 1.0, 1.0},
        {0, 0.9, 0.5, 1.0, 1.0}};
    const SynchronisedPlan plan =
        plan_synchronised(ProfileKind::Trapezoidal, q0, q1, limits, {"1", "2", "3"});
    return sample_trajectory(plan, nf);
}

// Every entry of a MATLAB variable read back, column-major, as doubles; its dimensions.
struct MatVariable {
    std::vector<std::size_t> dims;
    std::vector<double> values;
    bool is_double = false;
};

MatVariable read_variable(mat_t* file, const char* name) {
    MatVariable result;
    matvar_t* variable = Mat_VarRead(file, name);
    if (variable == nullptr) return result;
    result.is_double = variable->class_type == MAT_C_DOUBLE && variable->data_type == MAT_T_DOUBLE;
    std::size_t count = 1;
    for (int r = 0; r < variable->rank; ++r) {
        result.dims.push_back(variable->dims[r]);
        count *= variable->dims[r];
    }
    if (result.is_double && variable->data != nullptr) {
        const double* data = static_cast<const double*>(variable->data);
        result.values.assign(data, data + count);
    }
    Mat_VarFree(variable);
    return result;
}

bool same_bits(const std::vector<double>& values, const double* expected, std::size_t count) {
    return values.size() == count &&
           std::memcmp(values.data(), expected, count * sizeof(double)) == 0;
}

// A fresh temporary folder, removed with its contents however the test ends.
struct ScratchFolder {
    explicit ScratchFolder(const std::string& stem) : path(test::make_temporary_folder(stem)) {}
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    const std::string path;
};

std::vector<std::string> folder_listing(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    return names;
}

}  // namespace

TEST_CASE("The .mat file reads back with matio with the same numbers", "[trajectory_file]") {
    const ScratchFolder scratch("trajectory-mat");
    const std::string& folder = scratch.path;
    const std::string path = folder + "/Trajectory.mat";
    const SampledTrajectory samples = example_samples(57);
    write_trajectory_mat(path, samples);
    CHECK(folder_listing(folder) == std::vector<std::string>{"Trajectory.mat"});

    mat_t* file = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
    REQUIRE(file != nullptr);
    CHECK(Mat_GetVersion(file) == MAT_FT_MAT5);
    const MatVariable Q = read_variable(file, "Q");
    const MatVariable Qd = read_variable(file, "Qd");
    const MatVariable Qdd = read_variable(file, "Qdd");
    const MatVariable t = read_variable(file, "t");
    const MatVariable T = read_variable(file, "execution_time");
    Mat_Close(file);

    const std::vector<std::size_t> n_by_nf = {3, 57};
    for (const MatVariable* v : {&Q, &Qd, &Qdd}) {
        CHECK(v->is_double);
        CHECK(v->dims == n_by_nf);
    }
    CHECK(t.dims == std::vector<std::size_t>{1, 57});
    CHECK(T.dims == std::vector<std::size_t>{1, 1});
    CHECK(same_bits(Q.values, samples.Q.data(), 3 * 57));
    CHECK(same_bits(Qd.values, samples.Qd.data(), 3 * 57));
    CHECK(same_bits(Qdd.values, samples.Qdd.data(), 3 * 57));
    CHECK(same_bits(t.values, samples.t.data(), 57));
    CHECK(same_bits(T.values, &samples.execution_time, 1));
    // MATLAB's layout: Q(2, 57) is joint 2's last frame.
    REQUIRE(Q.values.size() == 3 * 57);
    CHECK(Q.values[1 + 3 * 56] == 0.85);
}

TEST_CASE("The trajectory CSV parses back to the same doubles", "[trajectory_file]") {
    const ScratchFolder scratch("trajectory-csv");
    const std::string& folder = scratch.path;
    const std::string path = folder + "/trajectory.csv";
    const SampledTrajectory samples = example_samples(23);
    write_trajectory_csv(path, samples);
    std::ifstream in(path);
    std::string line;
    REQUIRE(std::getline(in, line));
    CHECK(line == "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3");
    int row = 0;
    while (std::getline(in, line)) {
        std::vector<double> values;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) {
            char* end = nullptr;
            values.push_back(std::strtod(cell.c_str(), &end));
            CHECK(*end == '\0');
        }
        CAPTURE(row, line);
        REQUIRE(values.size() == 10);
        CHECK(values[0] == samples.t[row]);
        for (int i = 0; i < 3; ++i) {
            CHECK(values[1 + i] == samples.Q(i, row));
            CHECK(values[4 + i] == samples.Qd(i, row));
            CHECK(values[7 + i] == samples.Qdd(i, row));
        }
        ++row;
    }
    CHECK(row == 23);
    CHECK(folder_listing(folder) == std::vector<std::string>{"trajectory.csv"});
}

TEST_CASE("A trajectory file replaces the previous one whole", "[trajectory_file]") {
    const ScratchFolder scratch("trajectory-replace");
    const std::string& folder = scratch.path;
    const std::string path = folder + "/Trajectory.mat";
    write_trajectory_mat(path, example_samples(10));
    write_trajectory_mat(path, example_samples(12));
    mat_t* file = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
    REQUIRE(file != nullptr);
    CHECK(read_variable(file, "t").dims == std::vector<std::size_t>{1, 12});
    Mat_Close(file);
    CHECK(folder_listing(folder).size() == 1);
}

TEST_CASE("Unwritable trajectory paths are InputErrors naming the path", "[trajectory_file]") {
    const ScratchFolder scratch("trajectory-bad");
    const std::string& folder = scratch.path;
    const SampledTrajectory samples = example_samples(5);
    const std::string missing = folder + "/no/such/folder/Trajectory.mat";
    CHECK_THROWS_WITH(write_trajectory_mat(missing, samples, "--mat"),
                      Contains("--mat") && Contains(missing));
    CHECK_THROWS_WITH(write_trajectory_csv(missing, samples, "--csv"),
                      Contains("--csv") && Contains(missing));
    CHECK_THROWS_WITH(write_trajectory_mat(folder, samples, "--mat"), Contains(folder));
    SampledTrajectory broken = samples;
    broken.Qd.resize(3, 4);
    CHECK_THROWS_AS(write_trajectory_mat(folder + "/x.mat", broken), InputError);
    CHECK(folder_listing(folder).empty());
}
