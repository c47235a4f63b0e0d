// Jena ARQ's side of bench/jena/sparql_compare.sh: the same N-Triples file in an in-memory
// model, the same query file (id<TAB>query per line), each query's answer count and the best of
// REPS runs (query parsing, execution and reading every solution).
// Usage: java ArqQueries DATA.nt QUERIES.rq [REPS]
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.List;

import org.apache.jena.query.Query;
import org.apache.jena.query.QueryExecution;
import org.apache.jena.query.QueryExecutionFactory;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.query.ResultSet;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.RDFDataMgr;

public class ArqQueries {
  public static void main(String[] argv) throws Exception {
    int reps = argv.length > 2 ? Integer.parseInt(argv[2]) : 3;
    long t0 = System.nanoTime();
    Model model = ModelFactory.createDefaultModel();
    RDFDataMgr.read(model, argv[0]);
    System.out.printf("jena: %d triples loaded in %.1f s%n", model.size(), (System.nanoTime() - t0) / 1e9);
    String prefixes = "PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>\n"
        + "PREFIX ub: <http://swat.cse.lehigh.edu/onto/univ-bench.owl#>\n";
    List<String> lines = Files.readAllLines(Paths.get(argv[1]));
    for (String line : lines) {
      if (line.isEmpty() || line.startsWith("#")) continue;
      int tab = line.indexOf('\t');
      String id = line.substring(0, tab);
      String text = prefixes + line.substring(tab + 1);
      double best = Double.MAX_VALUE;
      long rows = 0;
      for (int r = 0; r < reps; ++r) {
        long t = System.nanoTime();
        Query q = QueryFactory.create(text);
        try (QueryExecution qe = QueryExecutionFactory.create(q, model)) {
          ResultSet rs = qe.execSelect();
          long n = 0;
          while (rs.hasNext()) {
            rs.next();
            ++n;
          }
          rows = n;
        }
        best = Math.min(best, (System.nanoTime() - t) / 1e6);
      }
      System.out.printf("%s\t%d\t%.3f ms%n", id, rows, best);
    }
  }
}
