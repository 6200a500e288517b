package org.mbcap.protocol;

import java.util.List;

/**
 * Tells how far a multicopter travels while it stops from a given ground speed: the dbrake =
 * f(speed) of paper Eq. 2 and Fig. 4, as a piecewise linear fit (reference §1.3).
 *
 * <p>The fit is data, not code, because it must match how the flown copter really stops
 * (reference Decision 2). Piece {@code i} applies from its {@code fromSpeed} up to the next
 * piece's.
 *
 * @param pieces the fit, ordered by increasing {@code fromSpeed}, the first from 0
 */
public record BrakeModel(List<Piece> pieces) {

    /**
     * One linear piece: {@code distance = slope * v + intercept} for {@code v >= fromSpeed}.
     *
     * @param fromSpeed lowest speed the piece applies to [m/s]
     * @param slope [s]
     * @param intercept [m]
     */
    public record Piece(double fromSpeed, double slope, double intercept) {
        /** Checks that the numbers are finite. */
        public Piece {
            if (!Double.isFinite(fromSpeed) || !Double.isFinite(slope)
                    || !Double.isFinite(intercept) || fromSpeed < 0) {
                throw new IllegalArgumentException("brake piece must be finite with fromSpeed "
                        + ">= 0: " + fromSpeed + ", " + slope + ", " + intercept);
            }
        }
    }

    /**
     * The fit measured when the reference's UAV stopped in LOITER (reference §1.3, 2018-11 to
     * 2019-07). It is the fit behind the paper's 12 to 17 predicted points and 328 to 448-byte
     * beacons (paper §4.4), so the MBCAP-e preset uses it.
     */
    public static final BrakeModel LOITER_FIT = new BrakeModel(List.of(
            new Piece(0, 2.76, -0.42),
            new Piece(5, 0.58, 10.48),
            new Piece(7.5, 1.8, 1.33)));

    /** The later fit measured when stopping in BRAKE mode (reference §1.3, HEAD). */
    public static final BrakeModel BRAKE_FIT = new BrakeModel(List.of(
            new Piece(0, 1.7, -0.1),
            new Piece(6, 1.3, 2.3),
            new Piece(8, 1.87, -2.26)));

    /** Checks the pieces are ordered and start at 0 m/s. */
    public BrakeModel {
        pieces = List.copyOf(pieces);
        if (pieces.isEmpty() || pieces.get(0).fromSpeed() != 0) {
            throw new IllegalArgumentException("the brake fit must start at 0 m/s");
        }
        for (int i = 1; i < pieces.size(); i++) {
            if (pieces.get(i).fromSpeed() <= pieces.get(i - 1).fromSpeed()) {
                throw new IllegalArgumentException("brake pieces must be ordered by speed");
            }
        }
    }

    /**
     * Returns the distance travelled while stopping from ground speed {@code speed} [m], never
     * negative.
     */
    public double stoppingDistance(double speed) {
        // Indexed, not for-each: each beacon's prediction asks, and the iterator showed in
        // profiles of 1000-UAV runs.
        Piece piece = pieces.get(0);
        for (int i = 1; i < pieces.size(); i++) {
            Piece p = pieces.get(i);
            if (speed >= p.fromSpeed()) {
                piece = p;
            }
        }
        return Math.max(0.0, piece.slope() * speed + piece.intercept());
    }
}
