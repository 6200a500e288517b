package org.mbcap.sim.paper;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Function;

/** What `paper` can reproduce, by name, in the paper's order: the runs of each and its maker. */
public final class PaperCatalogue {

    /** A table or figure: the runs it needs, and how its section is made from their results. */
    private record Piece(Function<PaperContext, List<? extends PaperRun<?>>> runs,
            Function<PaperContext, Section> section) {
    }

    private static final Map<String, Piece> ALL = new LinkedHashMap<>();

    static {
        ALL.put("fig4", new Piece(BrakeFigure::runs, BrakeFigure::fig4));
        ALL.put("fig5a", new Piece(EncounterFigures::fig5aRuns, EncounterFigures::fig5a));
        ALL.put("fig5b", new Piece(EncounterFigures::fig5bRuns, EncounterFigures::fig5b));
        ALL.put("fig6", new Piece(EncounterFigures::fig6Runs, EncounterFigures::fig6));
        ALL.put("fig7", new Piece(PredictionFigures::runs, PredictionFigures::fig7));
        ALL.put("fig8", new Piece(PredictionFigures::runs, PredictionFigures::fig8));
        ALL.put("table1", new Piece(OverheadTables::table1Runs, OverheadTables::table1));
        ALL.put("table2", new Piece(OverheadTables::table2Runs, OverheadTables::table2));
        ALL.put("table4", new Piece(FleetStudy::runs, FleetTables::table4));
        ALL.put("table5", new Piece(FleetStudy::runs, FleetTables::table5));
        ALL.put("fig16", new Piece(FleetStudy::runs, FleetTables::fig16));
        ALL.put("fig17", new Piece(FleetStudy::runs, FleetTables::fig17));
        ALL.put("fig18", new Piece(FleetStudy::runs, FleetTables::fig18and19));
    }

    private PaperCatalogue() {
    }

    /** Returns the section keys, in the paper's order. */
    public static List<String> keys() {
        return List.copyOf(ALL.keySet());
    }

    /**
     * Returns the section keys that {@code what} names: a key, an alias the paper uses
     * (fig5a, fig19, ...) or "all"; empty if it names nothing.
     */
    public static List<String> resolve(String what) {
        String w = what.toLowerCase(Locale.ROOT);
        return switch (w) {
            case "all" -> keys();
            case "fig5" -> List.of("fig5a", "fig5b");
            case "fig7a", "fig7b" -> List.of("fig7");
            case "fig16a", "fig16b" -> List.of("fig16");
            case "fig19" -> List.of("fig18");
            default -> ALL.containsKey(w) ? List.of(w) : List.of();
        };
    }

    /** Returns the runs section {@code key} needs. */
    static List<? extends PaperRun<?>> runs(String key, PaperContext ctx) {
        return ALL.get(key).runs().apply(ctx);
    }

    static Section produce(String key, PaperContext ctx) {
        return ALL.get(key).section().apply(ctx);
    }
}
