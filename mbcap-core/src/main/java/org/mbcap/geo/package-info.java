/**
 * Geography: WGS-84 to UTM through Proj4J with the zone fixed per run, the {@link
 * org.mbcap.geo.UtmPoint} value type, and the planar segment geometry the protocol uses
 * (projection onto a segment or line, distances, directions and signed turn angles).
 *
 * <p>All positions inside mbcap are UTM metres in one zone per run (ARCHITECTURE.md,
 * "Geography"), so two UAVs across a zone edge still share one plane.
 */
package org.mbcap.geo;
