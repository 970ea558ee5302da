// The one definition of each EigenSolver::compute that internal/eigen_solvers.hpp declares.
#include "sailcone/internal/eigen_solvers.hpp"

template Eigen::EigenSolver<Eigen::MatrixXd>& Eigen::EigenSolver<Eigen::MatrixXd>::compute<Eigen::MatrixXd>(
    const Eigen::EigenBase<Eigen::MatrixXd>& matrix, bool compute_eigenvectors);
template Eigen::EigenSolver<Eigen::Matrix4d>& Eigen::EigenSolver<Eigen::Matrix4d>::compute<Eigen::Matrix4d>(
    const Eigen::EigenBase<Eigen::Matrix4d>& matrix, bool compute_eigenvectors);
