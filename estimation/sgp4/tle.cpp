// Strict TLE parser. Column layout: Vallado et al. 2006 (AIAA 2006-6753), TLE format table;
// 1-based, inclusive columns as in that table.
#include "estimation/sgp4/tle.hpp"

#include "estimation/sgp4/tle_epoch.hpp"
#include "estimation/sgp4/tle_fields.hpp"

namespace adcs::est {

using tle_detail::columns;
using tle_detail::Field;

const char* to_string(TleField f) {
  switch (f) {
    case TleField::None: return "none";
    case TleField::Line1Length: return "line1.length";
    case TleField::Line2Length: return "line2.length";
    case TleField::Line1Number: return "line1.line_number";
    case TleField::Line2Number: return "line2.line_number";
    case TleField::Line1Checksum: return "line1.checksum";
    case TleField::Line2Checksum: return "line2.checksum";
    case TleField::Line1Separator: return "line1.separator";
    case TleField::Line2Separator: return "line2.separator";
    case TleField::CatalogNumber: return "line1.catalog_number";
    case TleField::CatalogNumber2: return "line2.catalog_number";
    case TleField::CatalogMismatch: return "catalog_number_mismatch";
    case TleField::Classification: return "line1.classification";
    case TleField::IntlDesignator: return "line1.intl_designator";
    case TleField::EpochYear: return "line1.epoch_year";
    case TleField::EpochDay: return "line1.epoch_day";
    case TleField::NdotOver2: return "line1.ndot_over_2";
    case TleField::NddotOver6: return "line1.nddot_over_6";
    case TleField::Bstar: return "line1.bstar";
    case TleField::EphemerisType: return "line1.ephemeris_type";
    case TleField::ElementSetNumber: return "line1.element_set_number";
    case TleField::Inclination: return "line2.inclination";
    case TleField::Raan: return "line2.raan";
    case TleField::Eccentricity: return "line2.eccentricity";
    case TleField::ArgPerigee: return "line2.arg_perigee";
    case TleField::MeanAnomaly: return "line2.mean_anomaly";
    case TleField::MeanMotion: return "line2.mean_motion";
    case TleField::RevNumber: return "line2.rev_number";
  }
  return "unknown";
}

int tle_checksum(const char* line) {
  int sum = 0;
  for (int i = 0; i < 68; ++i) {
    const char c = line[i];
    if (c == '\0') return -1;
    if (tle_detail::is_digit(c)) sum += c - '0';
    if (c == '-') sum += 1;
  }
  return sum % 10;
}

namespace {

constexpr int kLineLength = 69;

constexpr TleParseResult fail(Status s, TleField f, const char* why) {
  return TleParseResult{s, f, why};
}
constexpr TleParseResult format_error(TleField f, const char* why) {
  return fail(Status::InvalidArgument, f, why);
}
constexpr TleParseResult range_error(TleField f, const char* why) {
  return fail(Status::OutOfRange, f, why);
}
constexpr TleParseResult kOk{};

// Length without one trailing "\n" or "\r\n"; scans at most 72 characters.
int line_length(const char* s) {
  int n = tle_detail::bounded_length(s, kLineLength + 3);
  if (n > 0 && s[n - 1] == '\n') --n;
  if (n > 0 && s[n - 1] == '\r') --n;
  return n;
}

TleParseResult check_frame(const char* line, char number, TleField f_len, TleField f_num,
                           TleField f_sum, bool verify_checksum) {
  const int n = line_length(line);
  if (n < kLineLength) return format_error(f_len, "line shorter than 69 columns");
  if (n > kLineLength) return format_error(f_len, "line longer than 69 columns");
  if (line[0] != number) return format_error(f_num, "column 1 is not the line number");
  if (!tle_detail::is_digit(line[68])) return format_error(f_sum, "column 69 is not a digit");
  if (verify_checksum && tle_checksum(line) != line[68] - '0') {
    return fail(Status::Crc, f_sum, "mod-10 checksum mismatch");
  }
  return kOk;
}

// Columns that must be blank between fields.
TleParseResult check_separators(const char* line, const int* cols, int count, TleField f) {
  for (int i = 0; i < count; ++i) {
    if (line[cols[i] - 1] != ' ') return format_error(f, "separator column is not blank");
  }
  return kOk;
}

bool is_blank_or(char c, char lo, char hi) { return c == ' ' || (c >= lo && c <= hi); }

TleParseResult parse_ids(const char* l1, Tle& t) {
  if (!tle_detail::read_unsigned(columns(l1, 3, 7), false, t.catalog_number)) {
    return format_error(TleField::CatalogNumber, "not a 5-digit number");
  }
  const char c = l1[7];
  if (c != 'U' && c != 'C' && c != 'S') {
    return format_error(TleField::Classification, "not U, C or S");
  }
  t.classification = c;
  for (int i = 0; i < 8; ++i) {  // cols 10-17: YY NNN PPP (launch year, number, piece)
    const char d = l1[9 + i];
    const bool ok = i < 5 ? is_blank_or(d, '0', '9') : is_blank_or(d, 'A', 'Z');
    if (!ok) return format_error(TleField::IntlDesignator, "not YYNNNPPP");
    t.intl_designator[i] = d;
  }
  t.intl_designator[8] = '\0';
  return kOk;
}

TleParseResult parse_epoch(const char* l1, Tle& t) {
  std::uint32_t yy = 0;
  if (!tle_detail::is_digit(l1[18]) || !tle_detail::is_digit(l1[19]) ||
      !tle_detail::read_unsigned(columns(l1, 19, 20), false, yy)) {
    return format_error(TleField::EpochYear, "not a 2-digit year");
  }
  std::uint32_t day = 0;
  double frac = 0.0;
  if (!tle_detail::read_unsigned(columns(l1, 21, 23), false, day) || l1[23] != '.' ||
      !tle_detail::read_implied_fraction(columns(l1, 25, 32), frac)) {
    return format_error(TleField::EpochDay, "not DDD.DDDDDDDD");
  }
  const std::int32_t year = tle_full_year(static_cast<std::int32_t>(yy));
  const bool leap = (year % 4) == 0;  // exact for 1957..2056
  if (day < 1U || day > (leap ? 366U : 365U)) {
    return range_error(TleField::EpochDay, "day of year outside 1..365 (366)");
  }
  t.epoch_year = year;
  t.epoch_day = static_cast<double>(day) + frac;
  tle_epoch_to_jd(year, static_cast<std::int32_t>(day), frac, t.epoch_jd_day,
                  t.epoch_jd_fraction);
  return kOk;
}

TleParseResult parse_drag(const char* l1, Tle& t) {
  if (!tle_detail::read_decimal(columns(l1, 34, 43), t.ndot_over_2)) {
    return format_error(TleField::NdotOver2, "not [s].DDDDDDDD");
  }
  if (!(t.ndot_over_2 > -1.0 && t.ndot_over_2 < 1.0)) {
    return range_error(TleField::NdotOver2, "|ndot/2| >= 1 rev/day^2");
  }
  if (!tle_detail::read_exponent_field(columns(l1, 45, 52), t.nddot_over_6)) {
    return format_error(TleField::NddotOver6, "not sMMMMMsE");
  }
  if (!tle_detail::read_exponent_field(columns(l1, 54, 61), t.bstar)) {
    return format_error(TleField::Bstar, "not sMMMMMsE");
  }
  const char e = l1[62];
  if (!is_blank_or(e, '0', '9')) return format_error(TleField::EphemerisType, "not a digit");
  t.ephemeris_type = static_cast<std::uint8_t>(e == ' ' ? 0 : e - '0');
  std::uint32_t set = 0;
  if (!tle_detail::read_unsigned(columns(l1, 65, 68), true, set)) {
    return format_error(TleField::ElementSetNumber, "not a number");
  }
  t.element_set_number = static_cast<std::uint16_t>(set);
  return kOk;
}

TleParseResult parse_line1(const char* l1, Tle& t) {
  static constexpr int kSep1[] = {2, 9, 18, 33, 44, 53, 62, 64};
  TleParseResult r = check_separators(l1, kSep1, 8, TleField::Line1Separator);
  if (r.ok()) r = parse_ids(l1, t);
  if (r.ok()) r = parse_epoch(l1, t);
  if (r.ok()) r = parse_drag(l1, t);
  return r;
}

// An angle field "DDD.DDDD" in [lo, hi] (hi_open: [lo, hi)).
TleParseResult parse_angle(Field f, TleField id, double lo, double hi, bool hi_open,
                           double& out) {
  if (!tle_detail::read_decimal(f, out)) return format_error(id, "not a decimal number");
  const bool in = out >= lo && (hi_open ? out < hi : out <= hi);
  if (!in) return range_error(id, hi_open ? "outside [0,360) deg" : "outside [0,180] deg");
  return kOk;
}

TleParseResult parse_line2(const char* l2, Tle& t, std::uint32_t& catalog2) {
  static constexpr int kSep2[] = {2, 8, 17, 26, 34, 43, 52};
  TleParseResult r = check_separators(l2, kSep2, 7, TleField::Line2Separator);
  if (!r.ok()) return r;
  if (!tle_detail::read_unsigned(columns(l2, 3, 7), false, catalog2)) {
    return format_error(TleField::CatalogNumber2, "not a 5-digit number");
  }
  r = parse_angle(columns(l2, 9, 16), TleField::Inclination, 0.0, 180.0, false,
                  t.inclination_deg);
  if (r.ok()) {
    r = parse_angle(columns(l2, 18, 25), TleField::Raan, 0.0, 360.0, true, t.raan_deg);
  }
  if (r.ok() && !tle_detail::read_implied_fraction(columns(l2, 27, 33), t.eccentricity)) {
    r = format_error(TleField::Eccentricity, "not 7 digits (implied leading decimal)");
  }
  if (r.ok()) {
    r = parse_angle(columns(l2, 35, 42), TleField::ArgPerigee, 0.0, 360.0, true,
                    t.arg_perigee_deg);
  }
  if (r.ok()) {
    r = parse_angle(columns(l2, 44, 51), TleField::MeanAnomaly, 0.0, 360.0, true,
                    t.mean_anomaly_deg);
  }
  if (!r.ok()) return r;
  if (!tle_detail::read_decimal(columns(l2, 53, 63), t.mean_motion_rev_day)) {
    return format_error(TleField::MeanMotion, "not a decimal number");
  }
  if (!(t.mean_motion_rev_day > 0.0 && t.mean_motion_rev_day < 20.0)) {
    return range_error(TleField::MeanMotion, "outside (0, 20) rev/day");
  }
  if (!tle_detail::read_unsigned(columns(l2, 64, 68), true, t.rev_number)) {
    return format_error(TleField::RevNumber, "not a number");
  }
  return kOk;
}

}  // namespace

TleParseResult parse_tle(const char* line1, const char* line2, Tle& out,
                         const TleParseOptions& options) {
  if (line1 == nullptr) return format_error(TleField::Line1Length, "null line");
  if (line2 == nullptr) return format_error(TleField::Line2Length, "null line");
  TleParseResult r = check_frame(line1, '1', TleField::Line1Length, TleField::Line1Number,
                                 TleField::Line1Checksum, options.verify_checksum);
  if (!r.ok()) return r;
  r = check_frame(line2, '2', TleField::Line2Length, TleField::Line2Number,
                  TleField::Line2Checksum, options.verify_checksum);
  if (!r.ok()) return r;
  Tle t{};
  std::uint32_t catalog2 = 0;
  r = parse_line1(line1, t);
  if (r.ok()) r = parse_line2(line2, t, catalog2);
  if (!r.ok()) return r;
  if (catalog2 != t.catalog_number) {
    return format_error(TleField::CatalogMismatch, "lines 1 and 2 name different satellites");
  }
  out = t;
  return kOk;
}

}  // namespace adcs::est
