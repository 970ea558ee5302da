// sailcone internal — one compiled copy of Eigen's general eigenvalue solver for the two matrix
// types the tool decomposes: the dynamic-size Jacobians and monodromies (numeric/stability's
// Floquet multipliers, the normal-form coefficients, linear/) and the 4×4 Jacobians of the
// reduced dynamics (numeric/equilibrium_branches, numeric/stability, periodic/hopf_curve). No
// equation of the paper; a build-time measure only.
//
// EigenSolver::compute (a real Schur form, then the eigenvectors) is the heaviest template the
// tool instantiates: 12.6 s of -O3 compile time for MatrixXd and 11.3 s for Matrix4d in a file
// of its own. Every unity batch that named the solver paid it again (nine times across the
// library and the tests). These explicit instantiation declarations leave one definition, in
// src/internal/eigen_solvers.cpp. The code compiled is the same, so the numbers are too.
// Include it wherever an EigenSolver of either type is built; one built from an expression
// (a.transpose()) instantiates its own compute, so evaluate it into the matrix type first.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

extern template Eigen::EigenSolver<Eigen::MatrixXd>& Eigen::EigenSolver<Eigen::MatrixXd>::compute<Eigen::MatrixXd>(
    const Eigen::EigenBase<Eigen::MatrixXd>& matrix, bool compute_eigenvectors);
extern template Eigen::EigenSolver<Eigen::Matrix4d>& Eigen::EigenSolver<Eigen::Matrix4d>::compute<Eigen::Matrix4d>(
    const Eigen::EigenBase<Eigen::Matrix4d>& matrix, bool compute_eigenvectors);
