package org.mbcap.companion;

import picocli.CommandLine;

/** Reads the version from the jar's manifest (Implementation-Version). */
public final class VersionProvider implements CommandLine.IVersionProvider {

    @Override
    public String[] getVersion() {
        return new String[] {"mbcap-companion " + version(),
            "Java " + System.getProperty("java.version")};
    }

    /** Returns the version string, or "dev" outside a jar. */
    public static String version() {
        String v = VersionProvider.class.getPackage().getImplementationVersion();
        return v == null ? "dev" : v;
    }
}
