// SPDX-License-Identifier: MIT
#include "io/trajectory_file.hpp"

#include <matio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <locale>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/output_staging.hpp"
#include "math/input_error.hpp"

namespace robomech {
namespace fs = std::filesystem;

namespace {

void check_shapes(const SampledTrajectory& samples, const std::string& what) {
    const Eigen::Index nf = samples.t.size();
    const Eigen::Index n = samples.Q.rows();
    if (samples.Q.cols() != nf || samples.Qd.rows() != n || samples.Qd.cols() != nf ||
        samples.Qdd.rows() != n || samples.Qdd.cols() != nf)
        throw InputError(what + ": Q, Qd, Qdd must all be n x nf with nf = " + std::to_string(nf) +
                         " frames");
}

// matio keeps the pointer (MAT_F_DONT_COPY_DATA) and does not free it; it only reads it.
bool write_variable(mat_t* file, const char* name, const double* data, std::size_t rows,
                    std::size_t cols) {
    std::size_t dims[2] = {rows, cols};
    matvar_t* variable = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                       const_cast<double*>(data), MAT_F_DONT_COPY_DATA);
    if (variable == nullptr) return false;
    const bool written = Mat_VarWrite(file, variable, MAT_COMPRESSION_NONE) == 0;
    Mat_VarFree(variable);
    return written;
}

// True when the variable `name` in `file` holds exactly rows x cols doubles equal to `data`.
bool variable_reads_back(mat_t* file, const char* name, const double* data, std::size_t rows,
                         std::size_t cols) {
    matvar_t* variable = Mat_VarRead(file, name);
    if (variable == nullptr) return false;
    const bool same = variable->rank == 2 && variable->dims[0] == rows &&
                      variable->dims[1] == cols && variable->data_type == MAT_T_DOUBLE &&
                      variable->data != nullptr &&
                      std::memcmp(variable->data, data, rows * cols * sizeof(double)) == 0;
    Mat_VarFree(variable);
    return same;
}

// matio does not report a short write (a full disk, a file-size limit): read the finished file
// back, so that a truncated one is never renamed over a good one.
bool mat_file_reads_back(const fs::path& path, const SampledTrajectory& samples) {
    mat_t* file = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
    if (file == nullptr) return false;
    const std::size_t n = static_cast<std::size_t>(samples.Q.rows());
    const std::size_t nf = static_cast<std::size_t>(samples.t.size());
    const bool same = variable_reads_back(file, "Q", samples.Q.data(), n, nf) &&
                      variable_reads_back(file, "Qd", samples.Qd.data(), n, nf) &&
                      variable_reads_back(file, "Qdd", samples.Qdd.data(), n, nf) &&
                      variable_reads_back(file, "t", samples.t.data(), 1, nf) &&
                      variable_reads_back(file, "execution_time", &samples.execution_time, 1, 1);
    Mat_Close(file);
    return same;
}

}  // namespace

std::string to_trajectory_csv(const SampledTrajectory& samples) {
    const Eigen::Index n = samples.Q.rows();
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text.precision(17);
    text << "t";
    for (const char* prefix : {"q", "qd", "qdd"})
        for (Eigen::Index i = 0; i < n; ++i) text << ',' << prefix << i + 1;
    text << '\n';
    for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
        text << samples.t[k];
        for (const Eigen::MatrixXd* block : {&samples.Q, &samples.Qd, &samples.Qdd})
            for (Eigen::Index i = 0; i < n; ++i) text << ',' << (*block)(i, k);
        text << '\n';
    }
    return text.str();
}

void write_trajectory_csv(const std::string& path, const SampledTrajectory& samples,
                          const std::string& what) {
    check_shapes(samples, what);
    write_file_atomically(path, to_trajectory_csv(samples), what);
}

void write_trajectory_mat(const std::string& path, const SampledTrajectory& samples,
                          const std::string& what) {
    check_shapes(samples, what);
    // In a staged output set the file goes to its staged copy; messages name `path`.
    const std::string where = staged_path(path);
    check_output_path(where, what);
    const fs::path target(where);
    const fs::path temporary = make_temporary_path(folder_of_path(where));
    mat_t* file = Mat_CreateVer(temporary.c_str(),
                                "robomech trajectory: Q, Qd, Qdd, t, "
                                "execution_time (SI)",
                                MAT_FT_MAT5);
    if (file == nullptr)
        throw InputError(what + ": could not create '" + temporary.string() + "' for '" + path +
                         "'");
    const std::size_t n = static_cast<std::size_t>(samples.Q.rows());
    const std::size_t nf = static_cast<std::size_t>(samples.t.size());
    // Eigen's default storage is column-major, as MATLAB's.
    const bool written = write_variable(file, "Q", samples.Q.data(), n, nf) &&
                         write_variable(file, "Qd", samples.Qd.data(), n, nf) &&
                         write_variable(file, "Qdd", samples.Qdd.data(), n, nf) &&
                         write_variable(file, "t", samples.t.data(), 1, nf) &&
                         write_variable(file, "execution_time", &samples.execution_time, 1, 1);
    const bool closed = Mat_Close(file) == 0;
    if (!written || !closed || !mat_file_reads_back(temporary, samples)) {
        std::remove(temporary.c_str());
        throw InputError(what + ": could not write '" + path + "' (through '" + temporary.string() +
                         "'); the previous file, if any, is unchanged");
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw InputError(what + ": could not rename '" + temporary.string() + "' to '" + path +
                         "': " + reason);
    }
}

}  // namespace robomech
