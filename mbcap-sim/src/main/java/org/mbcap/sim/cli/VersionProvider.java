package org.mbcap.sim.cli;

import picocli.CommandLine;

/** Reads the version from the jar's manifest (Implementation-Version). */
public final class VersionProvider implements CommandLine.IVersionProvider {

    @Override
    public String[] getVersion() {
        String v = VersionProvider.class.getPackage().getImplementationVersion();
        return new String[] {"mbcap-sim " + (v == null ? "(development build)" : v),
            "Java " + System.getProperty("java.version")};
    }

    /** Returns the version string, or "dev" outside a jar. */
    public static String version() {
        String v = VersionProvider.class.getPackage().getImplementationVersion();
        return v == null ? "dev" : v;
    }
}
