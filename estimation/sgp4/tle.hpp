// Two-line element set (TLE): strict, heap-free parser.
//
// Format: NORAD two-line element set, 69 columns per line, as described in Hoots & Roehrich,
// "Spacetrack Report No. 3" (1980) and Vallado, Crawford, Hujsak & Kelso, "Revisiting
// Spacetrack Report #3", AIAA 2006-6753, sect. "TLE format". Columns below are 1-based.
//
// The parser is strict: each line must be exactly 69 characters (one trailing "\n" or "\r\n"
// is tolerated), start with its line number, carry a valid mod-10 checksum in column 69
// (digits count their value, '-' counts 1, everything else 0), have spaces in the separator
// columns, and both lines must name the same catalogue number. Every numeric field is
// checked for format and physical range. A failure names the offending field.
//
// Vallado's verification file SGP4-VER.TLE appends start/stop/step times after column 69 of
// line 2 and three of its edited test cases (33333..33335) carry stale checksums; its
// reader (tests/unit/sgp4/verification_reader.*, host only) cuts line 2 to 69 columns and
// may switch the checksum test off. Flight code never does either.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::est {

/// Mean elements and bookkeeping of one TLE, in the units the TLE prints them.
struct Tle {
  std::uint32_t catalog_number = 0;   //!< NORAD catalogue number (line 1 cols 3-7)
  char classification = 'U';          //!< 'U', 'C' or 'S' (col 8)
  char intl_designator[9] = {};       //!< cols 10-17 as printed, NUL-terminated (may be blank)
  std::int32_t epoch_year = 0;        //!< 4-digit year (57-99 -> 19xx, 00-56 -> 20xx)
  double epoch_day = 0.0;             //!< day of year incl. fraction, 1.0 = Jan 1 0h UTC
  double epoch_jd_day = 0.0;          //!< [day] Julian date of 0h UTC of the epoch day (x.5)
  double epoch_jd_fraction = 0.0;     //!< [day] fraction of the day, in [0,1)
  double ndot_over_2 = 0.0;           //!< [rev/day^2] first derivative of mean motion / 2
  double nddot_over_6 = 0.0;          //!< [rev/day^3] second derivative of mean motion / 6
  double bstar = 0.0;                 //!< [1/earth radii] SGP4 drag term B*
  std::uint8_t ephemeris_type = 0;    //!< col 63 (0 or blank in distributed TLEs)
  std::uint16_t element_set_number = 0;  //!< cols 65-68
  double inclination_deg = 0.0;       //!< [deg] [0,180]
  double raan_deg = 0.0;              //!< [deg] right ascension of ascending node [0,360)
  double eccentricity = 0.0;          //!< [-] [0,1)
  double arg_perigee_deg = 0.0;       //!< [deg] [0,360)
  double mean_anomaly_deg = 0.0;      //!< [deg] [0,360)
  double mean_motion_rev_day = 0.0;   //!< [rev/day] Kozai mean motion, (0,20)
  std::uint32_t rev_number = 0;       //!< revolution number at epoch (cols 64-68 of line 2)
};

/// The TLE field a parse error refers to.
enum class TleField : std::uint8_t {
  None = 0,
  Line1Length,
  Line2Length,
  Line1Number,
  Line2Number,
  Line1Checksum,
  Line2Checksum,
  Line1Separator,   //!< a column that must be blank is not
  Line2Separator,
  CatalogNumber,    //!< line 1 cols 3-7
  CatalogNumber2,   //!< line 2 cols 3-7
  CatalogMismatch,  //!< lines 1 and 2 name different satellites
  Classification,
  IntlDesignator,
  EpochYear,
  EpochDay,
  NdotOver2,
  NddotOver6,
  Bstar,
  EphemerisType,
  ElementSetNumber,
  Inclination,
  Raan,
  Eccentricity,
  ArgPerigee,
  MeanAnomaly,
  MeanMotion,
  RevNumber,
};

/// Stable short name of a field, e.g. "line1.bstar", for logs and telemetry.
const char* to_string(TleField f);

/// Outcome of parse_tle(): Ok, or the status, the field and a static reason text.
struct [[nodiscard]] TleParseResult {
  Status status = Status::Ok;      //!< InvalidArgument (format), OutOfRange (value), Crc
  TleField field = TleField::None;
  const char* reason = "ok";       //!< static string, never NULL
  constexpr bool ok() const { return status == Status::Ok; }
  const char* field_name() const { return to_string(field); }
};

struct TleParseOptions {
  /// Verify the column-69 checksums. Only the verification-file reader switches this off.
  bool verify_checksum = true;
};

/// Parses two NUL-terminated TLE lines into out. out is written only on success.
TleParseResult parse_tle(const char* line1, const char* line2, Tle& out,
                         const TleParseOptions& options = TleParseOptions{});

/// Mod-10 checksum of the first 68 columns (digits: value, '-': 1, others: 0).
/// Returns -1 if the line is shorter than 68 characters.
int tle_checksum(const char* line);

}  // namespace adcs::est
