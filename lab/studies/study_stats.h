// Descriptive statistics of a study's runs: mean, sample standard deviation, standard error,
// median and quartiles (linear interpolation, R's type 7), and the 95% confidence interval of
// the mean from Student's t. Fisher's exact test compares two in-band counts, McNemar's two
// paired ones, and a count's Clopper-Pearson interval.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexafly {

struct Describe {
    int n = 0;
    double mean = 0, sd = 0, se = 0, median = 0, q25 = 0, q75 = 0, ciLo = 0, ciHi = 0;
};

/// Over the finite values, in the given order (sums in that order: deterministic).
Describe describe(const std::vector<double>& values);
nlohmann::ordered_json toJson(const Describe& d);

/// The 0.975 quantile of Student's t with df degrees of freedom.
double tQuantile975(int df);
/// Two-sided p of Fisher's exact test on the 2x2 table [[a, b], [c, d]].
double fisherExactTwoSided(int a, int b, int c, int d);
/// Two-sided p of McNemar's exact test for paired outcomes: b pairs changed one way, c the
/// other (binomial(b + c, 1/2), Boost.Math); 1 when no pair changed.
double mcnemarExactP(int b, int c);
/// The 95% Clopper-Pearson interval of a proportion, k successes in n trials (Boost.Math).
std::pair<double, double> clopperPearson95(int k, int n);

struct StudyRow;
/// A row's metric by name (NaN when empty or absent).
double studyCellValue(const StudyRow& r, const std::string& name);
/// A learning run's in_band metric (older rows without it: learn's rule on its last 20 iterations).
bool studyRowInBand(const StudyRow& r);

}  // namespace hexafly
