package org.mbcap.sim.stray;

/** A deliberate violation for {@code SimLayersTest}: a package the layering does not name. */
public final class StrayFixture {
}
