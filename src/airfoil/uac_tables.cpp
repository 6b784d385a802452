#include "airfoil/uac_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "core/embedded_data.hpp"
#include "core/error.hpp"

namespace stallflutter::airfoil {

namespace {

// Splits one CSV line into numbers; throws FileError naming the line.
std::vector<double> parse_numbers(const std::string& line, const std::string& source, int lineno,
                                  std::size_t expected) {
  std::vector<double> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    try {
      std::size_t pos = 0;
      out.push_back(std::stod(cell, &pos));
      while (pos < cell.size() && std::isspace(static_cast<unsigned char>(cell[pos]))) ++pos;
      if (pos != cell.size()) throw std::invalid_argument(cell);
    } catch (const std::exception&) {
      throw FileError(source, lineno, fmt::format("a number in every column, got '{}'", cell));
    }
  }
  if (out.size() != expected)
    throw FileError(source, lineno, fmt::format("{} comma-separated numbers, got {}", expected, out.size()));
  return out;
}

// Index i with x[i] <= v <= x[i+1] for v already clamped to [x.front(), x.back()].
inline void bracket_small(const std::vector<double>& x, double v, int& i, double& t) {
  const int n = static_cast<int>(x.size());
  i = 0;
  while (i < n - 2 && v > x[i + 1]) ++i;
  t = (v - x[i]) / (x[i + 1] - x[i]);
}

std::vector<std::string> data_lines(std::string_view csv) {
  std::vector<std::string> lines;
  std::string s(csv);
  std::stringstream ss(s);
  std::string line;
  while (std::getline(ss, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

GridBracket::GridBracket(const std::vector<double>& nodes)
    : x_(nodes), x0_(nodes.front()), xn_(nodes.back()), n_(static_cast<int>(nodes.size())) {
  for (int i = 0; i + 1 < n_; ++i) inv_dx_.push_back(1.0 / (x_[i + 1] - x_[i]));
  double hmin = x_.back() - x_.front();
  for (int i = 1; i < n_; ++i) hmin = std::min(hmin, x_[i] - x_[i - 1]);
  const double span = x_.back() - x_.front();
  const int nb = static_cast<int>(std::ceil(span / hmin * (1.0 + 1e-9))) + 1;
  inv_h_ = (nb - 1) / span * (1.0 - 1e-12);  // keeps (v - x0) * inv_h < nb - 1 inside the grid
  bucket_.resize(nb);
  int j = 0;
  for (int b = 0; b < nb; ++b) {
    const double v = x_.front() + b / inv_h_;
    while (j < n_ - 2 && x_[j + 1] <= v) ++j;
    bucket_[b] = j;
  }
}

UacTable UacTable::parse(std::string_view csv, const std::string& source, int line_offset) {
  const auto lines = data_lines(csv);
  if (lines.empty() || lines[0].rfind("alpha_deg,B,A,", 0) != 0)
    throw FileError(source, line_offset + 1, "header 'alpha_deg,B,A,<coefficient>'");
  std::map<std::tuple<double, double, double>, double> cells;
  std::vector<double> al, bl, aa;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    if (lines[k].empty() || lines[k][0] == '#') continue;
    const auto v = parse_numbers(lines[k], source, line_offset + static_cast<int>(k + 1), 4);
    if (!cells.emplace(std::make_tuple(v[0], v[1], v[2]), v[3]).second)
      throw FileError(source, line_offset + static_cast<int>(k + 1), "each (alpha, B, A) cell once");
    al.push_back(v[0]);
    bl.push_back(v[1]);
    aa.push_back(v[2]);
  }
  auto uniq = [](std::vector<double> x) {
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    return x;
  };
  UacTable t;
  t.source_ = source;
  t.coefficient_ = lines[0].substr(std::string("alpha_deg,B,A,").size());
  t.alpha_nodes_ = uniq(al);
  t.b_ = uniq(bl);
  t.a_ = uniq(aa);
  if (t.alpha_nodes_.size() < 2 || t.a_.size() < 2 || t.b_.size() < 2)
    throw FileError(source, 0, "at least two alpha, A and B values");
  if (cells.size() != t.alpha_nodes_.size() * t.a_.size() * t.b_.size())
    throw FileError(source, 0,
                    fmt::format("a complete grid of {} x {} x {} cells, got {}", t.alpha_nodes_.size(),
                                t.b_.size(), t.a_.size(), cells.size()));
  if (t.alpha_nodes_.front() != 0.0)
    throw FileError(source, 0, "alpha nodes starting at 0 deg (odd symmetry supplies alpha < 0)");
  for (double a : t.alpha_nodes_)
    if (a != std::floor(a)) throw FileError(source, 0, fmt::format("integer alpha nodes, got {}", a));
  t.bracket_a_ = GridBracket(t.a_);
  t.bracket_b_ = GridBracket(t.b_);
  t.alpha_max_ = t.alpha_nodes_.back();
  t.n_alpha_ = static_cast<int>(t.alpha_max_) + 1;
  t.n_a_ = t.a_.size();
  t.n_ba_ = t.b_.size() * t.a_.size();
  t.v_.assign(static_cast<std::size_t>(t.n_alpha_) * t.b_.size() * t.a_.size(), 0.0);
  // Resample to every integer degree by linear interpolation between the report's nodes.
  std::size_t lo = 0;
  for (int ia = 0; ia < t.n_alpha_; ++ia) {
    const double a = ia;
    while (lo + 1 < t.alpha_nodes_.size() - 1 && t.alpha_nodes_[lo + 1] <= a) ++lo;
    const double a0 = t.alpha_nodes_[lo], a1 = t.alpha_nodes_[lo + 1];
    const double w = std::clamp((a - a0) / (a1 - a0), 0.0, 1.0);
    for (std::size_t ib = 0; ib < t.b_.size(); ++ib)
      for (std::size_t iA = 0; iA < t.a_.size(); ++iA) {
        const double c0 = cells.at({a0, t.b_[ib], t.a_[iA]});
        const double c1 = cells.at({a1, t.b_[ib], t.a_[iA]});
        t.v_[(static_cast<std::size_t>(ia) * t.b_.size() + ib) * t.a_.size() + iA] = (1 - w) * c0 + w * c1;
      }
  }
  return t;
}

double UacTable::lookup_positive(double alpha_deg, double A, double B) const {
  return lookup_positive(alpha_deg, bracket_a_(A), bracket_b_(B));
}

double UacTable::lookup(double alpha_deg, double A, double B) const {
  return alpha_deg < 0.0 ? -lookup_positive(-alpha_deg, -A, -B) : lookup_positive(alpha_deg, A, B);
}

double UacTable::node(double alpha_deg, double B, double A) const {
  auto find = [](const std::vector<double>& x, double v, const char* what) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::abs(x[i] - v) < 1e-12) return static_cast<int>(i);
    throw InputError(what, fmt::format("{}", v), "a tabulated value");
  };
  find(alpha_nodes_, alpha_deg, "alpha_deg");
  return at(static_cast<int>(alpha_deg), find(b_, B, "B"), find(a_, A, "A"));
}

UacCellTable::UacCellTable(const UacTable& t)
    : bracket_a_(t.bracket_a_), bracket_b_(t.bracket_b_), alpha_max_(t.alpha_max_), n_alpha_(t.n_alpha_),
      n_b_(t.b_.size() - 1), n_a_(t.a_.size() - 1) {
  cells_.resize(static_cast<std::size_t>(n_alpha_ - 1) * n_b_ * n_a_);
  for (int ia = 0; ia + 1 < n_alpha_; ++ia)
    for (std::size_t ib = 0; ib < n_b_; ++ib)
      for (std::size_t iA = 0; iA < n_a_; ++iA) {
        Cell& c = cells_[(static_cast<std::size_t>(ia) * n_b_ + ib) * n_a_ + iA];
        for (int dA = 0; dA < 2; ++dA)
          for (int da = 0; da < 2; ++da)
            for (int db = 0; db < 2; ++db)
              c.v[4 * dA + 2 * da + db] = t.at(ia + da, static_cast<int>(ib) + db, static_cast<int>(iA) + dA);
      }
}

MachScalingTable MachScalingTable::parse(std::string_view csv, const std::string& source, int line_offset) {
  const auto lines = data_lines(csv);
  static const std::string five = "mach,alpha_sn_deg,cn_stall_ss,alpha_sm_original_deg,alpha_sm_revised_deg";
  static const std::string four = "mach,alpha_sn_deg,cn_stall_ss,alpha_sm_deg";
  if (lines.empty() || (lines[0] != five && lines[0] != four))
    throw FileError(source, line_offset + 1, "header '" + five + "' or '" + four + "'");
  const std::size_t cols = lines[0] == five ? 5 : 4;
  MachScalingTable t;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    if (lines[k].empty() || lines[k][0] == '#') continue;
    const int ln = line_offset + static_cast<int>(k + 1);
    const auto v = parse_numbers(lines[k], source, ln, cols);
    if (!t.mach.empty() && !(v[0] > t.mach.back())) throw FileError(source, ln, "Mach numbers strictly ascending");
    if (!(v[0] >= 0 && v[0] < 1)) throw FileError(source, ln, "Mach numbers in [0, 1)");
    for (std::size_t c = 1; c < cols; ++c)
      if (!(v[c] > 0)) throw FileError(source, ln, "positive stall angles and stall normal force");
    t.mach.push_back(v[0]);
    t.alpha_sn_deg.push_back(v[1]);
    t.cn_stall.push_back(v[2]);
    t.alpha_sm_orig_deg.push_back(v[3]);
    t.alpha_sm_rev_deg.push_back(cols == 5 ? v[4] : v[3]);
  }
  if (t.mach.size() < 2 || t.mach.front() != 0.0)
    throw FileError(source, line_offset, "at least two rows, the first at M = 0");
  t.mach_bracket = GridBracket(t.mach);
  return t;
}

MachScaling interpolate(const MachScalingTable& t, double mach, AlphaSmColumn col) {
  const auto& sm = col == AlphaSmColumn::Original ? t.alpha_sm_orig_deg : t.alpha_sm_rev_deg;
  const GridBracket::At at = t.mach_bracket(mach);  // clamped: Table IV held beyond 0.85
  const int i = at.i;
  const double w = at.t;
  auto lerp = [&](const std::vector<double>& y) { return (1 - w) * y[i] + w * y[i + 1]; };
  return {lerp(t.alpha_sn_deg), lerp(t.cn_stall), lerp(sm)};
}

namespace {
UacData load_uac_data() {
  UacData data{
      UacTable::parse(core::embedded("tr70-2/table1_cn.csv"), "data/tr70-2/table1_cn.csv"),
      UacTable::parse(core::embedded("tr70-2/table2_cm.csv"), "data/tr70-2/table2_cm.csv"),
      MachScalingTable::parse(core::embedded("tr70-2/table4_scaling.csv"), "data/tr70-2/table4_scaling.csv"),
      "NACA 0012 (TR 70-2 Tables I, II, IV)"};
  // The scaled lookup brackets A once for both tables.
  if (data.cn.a_values() != data.cm.a_values())
    throw FileError("data/tr70-2/table2_cm.csv", 0, "the same A values as Table I");
  return data;
}
}  // namespace

const UacData& uac_data() {
  static const UacData data = load_uac_data();
  return data;
}

UacData parse_unsteady_table(std::string_view text, const std::string& source) {
  const auto lines = data_lines(text);
  struct Part {
    std::string csv;
    int first_line = 0;  // 0-based line index of the section's header line
    bool seen = false;
  };
  std::map<std::string, Part> parts{{"airfoil", {}}, {"scaling", {}}, {"cn", {}}, {"cm", {}}};
  Part* cur = nullptr;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::string l = lines[k];
    while (!l.empty() && std::isspace(static_cast<unsigned char>(l.back()))) l.pop_back();
    if (l.empty() || l[0] == '#') {
      if (cur && cur->seen && !cur->csv.empty()) cur->csv += "\n";  // keep the line count
      continue;
    }
    if (l.front() == '[') {
      const std::string name = l.back() == ']' ? l.substr(1, l.size() - 2) : "";
      auto it = parts.find(name);
      if (it == parts.end())
        throw FileError(source, static_cast<int>(k + 1),
                        fmt::format("a section [airfoil], [scaling], [cn] or [cm], got '{}'", l));
      if (it->second.seen) throw FileError(source, static_cast<int>(k + 1), fmt::format("section {} once", l));
      cur = &it->second;
      cur->seen = true;
      cur->first_line = static_cast<int>(k + 1);
      continue;
    }
    if (!cur) throw FileError(source, static_cast<int>(k + 1), "a section header ([airfoil]) before the data");
    cur->csv += l + "\n";
  }
  for (const auto& [name, p] : parts)
    if (!p.seen || p.csv.empty())
      throw FileError(source, 0, fmt::format("a [{}] section with its data", name));
  // [airfoil]: "key: value" lines; only `name` is known.
  std::string name;
  {
    std::stringstream ss(parts["airfoil"].csv);
    std::string l;
    int ln = parts["airfoil"].first_line;
    while (std::getline(ss, l)) {
      ++ln;
      if (l.empty()) continue;
      const auto c = l.find(':');
      const std::string key = c == std::string::npos ? l : l.substr(0, c);
      if (key != "name" || c == std::string::npos) throw FileError(source, ln, "'name: <airfoil name>' in [airfoil]");
      name = l.substr(c + 1);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.erase(name.begin());
    }
    if (name.empty()) throw FileError(source, parts["airfoil"].first_line, "a non-empty 'name:' in [airfoil]");
  }
  UacData d{UacTable::parse(parts["cn"].csv, source, parts["cn"].first_line),
            UacTable::parse(parts["cm"].csv, source, parts["cm"].first_line),
            MachScalingTable::parse(parts["scaling"].csv, source, parts["scaling"].first_line), name};
  if (d.cn.coefficient() != "cn") throw FileError(source, parts["cn"].first_line + 1, "header 'alpha_deg,B,A,cn' in [cn]");
  if (d.cm.coefficient() != "cm") throw FileError(source, parts["cm"].first_line + 1, "header 'alpha_deg,B,A,cm' in [cm]");
  if (d.cn.a_values() != d.cm.a_values())
    throw FileError(source, parts["cm"].first_line + 1, "the same A values in [cm] as in [cn]");
  return d;
}

UacData read_unsteady_table(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw FileError(path, 0, "a readable unsteady airfoil table (cannot open the file)");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_unsteady_table(ss.str(), path);
}

std::string format_unsteady_table(const UacData& d, const std::string& header_comment) {
  std::string s = "# stallflutter unsteady airfoil table (the report's form: C_n and C_m at M = 0 against alpha, A, B,\n"
                  "# with the Mach scaling parameters of TR 70-2 Table IV); format: docs/unsteady_tables.md\n";
  if (!header_comment.empty()) {
    std::stringstream hc(header_comment);
    std::string l;
    while (std::getline(hc, l)) s += "# " + l + "\n";
  }
  s += "[airfoil]\nname: " + d.name + "\n[scaling]\n";
  s += "mach,alpha_sn_deg,cn_stall_ss,alpha_sm_original_deg,alpha_sm_revised_deg\n";
  const auto& t = d.scaling;
  for (std::size_t i = 0; i < t.mach.size(); ++i)
    s += fmt::format("{},{},{},{},{}\n", t.mach[i], t.alpha_sn_deg[i], t.cn_stall[i], t.alpha_sm_orig_deg[i],
                     t.alpha_sm_rev_deg[i]);
  for (const UacTable* tab : {&d.cn, &d.cm}) {
    s += fmt::format("[{0}]\nalpha_deg,B,A,{0}\n", tab == &d.cn ? "cn" : "cm");
    for (double a : tab->alpha_nodes_deg())
      for (double b : tab->b_values())
        for (double A : tab->a_values()) s += fmt::format("{},{},{},{}\n", a, b, A, tab->node(a, b, A));
  }
  return s;
}

}  // namespace stallflutter::airfoil
