#pragma once
// tracks.geojson: the truth and navigation tracks of a run as GeoJSON (RFC 7946), split so
// that every outage is its own feature and a map can style it apart.

#include <string>

#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// A FeatureCollection with, for every Track in order, one feature per maximal run of
/// consecutive points sharing the same `outage` value. Every segment after a track's first
/// starts with the last point of the segment before it, so the drawn line has no gaps; a
/// segment with a single position (a one-point track) is a Point, every other a LineString.
/// Coordinates are [lon, lat] in degrees with 7 decimals (about 1 cm). Properties:
/// vehicle, scheme (null for the truth), method ("truth" or the method's id), visible_sats
/// (null for the truth), outage (its id, 0 outside every outage), in_outage (bool),
/// start_s and end_s (scenario time of the segment's own first and last point [s]).
/// Tracks without points give no feature. Throws DataError naming the vehicle, method and
/// time for a latitude or longitude that is not finite.
std::string tracks_geojson(const RunResults& run);

}  // namespace sumonav::results
