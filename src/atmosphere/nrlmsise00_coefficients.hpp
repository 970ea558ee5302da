// sailcone — the NRLMSISE-00 coefficient tables (data, generated; see the .cpp's header).
// Names follow the model's own block data so that the equations in nrlmsise00.cpp can be
// read against the model's published description: pt (exospheric temperature), pd (species
// densities at the lower boundary: He, O, N2, Tlb, O2, Ar, H, N, anomalous O), ps (the
// temperature-gradient parameter S), pdl (turbopause and chemistry), ptm and pdm (lower
// boundary), ptl and pma (lower-thermosphere and mesosphere temperature nodes), sam
// (unused by the model), pavgm (middle-atmosphere averages).
#pragma once

namespace sailcone::atmosphere::nrlmsise00_data {

extern const double pt[150];
extern const double pd[9][150];
extern const double ps[150];
extern const double pdl[2][25];
extern const double ptm[10];
extern const double pdm[8][10];
extern const double ptl[4][100];
extern const double pma[10][100];
extern const double sam[100];
extern const double pavgm[10];

}  // namespace sailcone::atmosphere::nrlmsise00_data
