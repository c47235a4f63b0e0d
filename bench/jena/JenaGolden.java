// Golden closures for ontoplan's Jena conformance tests: the triples Jena's GenericRuleReasoner
// (default, hybrid mode) infers beyond the data, as N-Triples. Usage: JenaGolden RULES DATA OUT
import java.io.*;
import java.util.*;
import org.apache.jena.graph.*;
import org.apache.jena.sparql.graph.GraphFactory;
import org.apache.jena.util.iterator.ExtendedIterator;
import org.apache.jena.rdf.model.*;
import org.apache.jena.reasoner.rulesys.*;
import org.apache.jena.riot.*;

public class JenaGolden {
  public static void main(String[] a) throws Exception {
    Model data = ModelFactory.createDefaultModel();
    RDFDataMgr.read(data, a[1]);
    List<Rule> rules = Rule.rulesFromURL("file:" + a[0]);
    GenericRuleReasoner r = new GenericRuleReasoner(rules);
    if (a.length > 3) r.setMode(a[3].equals("forward") ? GenericRuleReasoner.FORWARD_RETE : GenericRuleReasoner.HYBRID);
    InfModel inf = ModelFactory.createInfModel(r, data);
    Graph out = GraphFactory.createDefaultGraph();
    ExtendedIterator<Triple> it = inf.getGraph().find(Node.ANY, Node.ANY, Node.ANY);
    while (it.hasNext()) {
      Triple t = it.next();
      if (!data.getGraph().contains(t)) out.add(t);
    }
    try (OutputStream o = new FileOutputStream(a[2])) { RDFDataMgr.write(o, out, Lang.NTRIPLES); }
  }
}
