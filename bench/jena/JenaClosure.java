// The baseline of the reasoner benchmark: Apache Jena's forward RETE engine on the same rule and
// data files, timed the same way (materialisation only, after loading), writing the closure as
// N-Triples for comparison. Registers the math builtins ontoplan adds for geometry rules
// (absolute, sqrt, sin, cos, atan2, pi), which Jena does not have.
// Usage: java JenaClosure RULES OUT.nt DATA...
import java.io.FileOutputStream;
import java.io.OutputStream;
import java.util.List;
import java.util.function.DoubleBinaryOperator;
import java.util.function.DoubleUnaryOperator;

import org.apache.jena.datatypes.xsd.XSDDatatype;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.rdf.model.InfModel;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.reasoner.rulesys.BuiltinRegistry;
import org.apache.jena.reasoner.rulesys.GenericRuleReasoner;
import org.apache.jena.reasoner.rulesys.Rule;
import org.apache.jena.reasoner.rulesys.RuleContext;
import org.apache.jena.reasoner.rulesys.Util;
import org.apache.jena.reasoner.rulesys.builtins.BaseBuiltin;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;

public class JenaClosure {
  /** A numeric function builtin: the last argument is bound to f(the others). */
  static final class MathBuiltin extends BaseBuiltin {
    private final String name;
    private final int inputs;
    private final DoubleBinaryOperator f;

    MathBuiltin(String name, int inputs, DoubleBinaryOperator f) {
      this.name = name;
      this.inputs = inputs;
      this.f = f;
    }

    @Override public String getName() { return name; }
    @Override public int getArgLength() { return inputs + 1; }

    @Override public boolean bodyCall(Node[] args, int length, RuleContext context) {
      checkArgs(length, context);
      double[] x = new double[2];
      for (int i = 0; i < inputs; ++i) {
        Node n = getArg(i, args, context);
        if (!n.isLiteral() || !(n.getLiteralValue() instanceof Number)) return false;
        x[i] = ((Number) n.getLiteralValue()).doubleValue();
      }
      double r = f.applyAsDouble(x[0], x[1]);
      if (Double.isNaN(r) || Double.isInfinite(r)) return false;
      Node out = NodeFactory.createLiteral(Double.toString(r), XSDDatatype.XSDdouble);
      return context.getEnv().bind(args[inputs], out);
    }
  }

  static void unary(String name, DoubleUnaryOperator f) {
    BuiltinRegistry.theRegistry.register(new MathBuiltin(name, 1, (a, b) -> f.applyAsDouble(a)));
  }

  public static void main(String[] argv) throws Exception {
    if (argv.length < 3) {
      System.err.println("usage: JenaClosure RULES OUT.nt DATA...");
      System.exit(2);
    }
    unary("absolute", Math::abs);
    unary("sqrt", Math::sqrt);
    unary("sin", Math::sin);
    unary("cos", Math::cos);
    BuiltinRegistry.theRegistry.register(new MathBuiltin("atan2", 2, Math::atan2));
    BuiltinRegistry.theRegistry.register(new MathBuiltin("pi", 0, (a, b) -> Math.PI));

    Model data = ModelFactory.createDefaultModel();
    for (int i = 2; i < argv.length; ++i) RDFDataMgr.read(data, argv[i]);
    List<Rule> rules = Rule.rulesFromURL("file:" + argv[0]);
    GenericRuleReasoner reasoner = new GenericRuleReasoner(rules);
    reasoner.setMode(GenericRuleReasoner.FORWARD_RETE);
    long t0 = System.nanoTime();
    InfModel inf = ModelFactory.createInfModel(reasoner, data);
    inf.prepare();
    double seconds = (System.nanoTime() - t0) / 1e9;
    long derived = inf.size() - data.size();
    System.out.printf("jena: %d asserted, %d derived in %.3f s = %.0f derived/s%n", data.size(),
                      derived, seconds, derived / seconds);
    try (OutputStream out = new FileOutputStream(argv[1])) {
      RDFDataMgr.write(out, inf, Lang.NTRIPLES);
    }
  }
}
