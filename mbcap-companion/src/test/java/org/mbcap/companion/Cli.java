package org.mbcap.companion;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import picocli.CommandLine;

/** Runs mbcap-companion in-process, as a user would on the command line. */
final class Cli {

    private static final ObjectMapper JSON = new ObjectMapper();

    /** One run: exit code, stdout, stderr. */
    record Result(int code, String out, String err) {

        /** Returns stdout parsed as JSON, one object a line. */
        List<JsonNode> jsonLines() {
            List<JsonNode> nodes = new ArrayList<>();
            for (String line : out.split("\n")) {
                if (!line.isBlank()) {
                    try {
                        nodes.add(JSON.readTree(line));
                    } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
                        throw new UncheckedIOException("not JSON: " + line, e);
                    }
                }
            }
            return nodes;
        }

        /** Returns the only JSON line of stdout. */
        JsonNode json() {
            List<JsonNode> n = jsonLines();
            if (n.size() != 1) {
                throw new AssertionError("expected one JSON line, got: " + out + err);
            }
            return n.get(0);
        }

        @Override
        public String toString() {
            return "exit " + code + "\n" + out + err;
        }
    }

    private Cli() {
    }

    /** Runs {@code mbcap-companion args...}. */
    static Result run(String... args) {
        CommandLine cmd = Main.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cmd.setOut(new PrintWriter(out, true));
        cmd.setErr(new PrintWriter(err, true));
        int code = cmd.execute(args);
        return new Result(code, out.toString(), err.toString());
    }
}
