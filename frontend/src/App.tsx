import { type FormEvent, type ReactNode, useCallback, useEffect, useState } from "react";
import { call, isMissingEndpoint } from "./api";
import type { UserOut } from "./client/types.gen";
import { currentSession, getVocabulary, listPrototypes, loginSession, logout } from "./client/sdk.gen";
import { Link, match, navigate, useLocation } from "./router";
import { type Role, roleAtLeast, SessionContext, type SessionInfo } from "./session";
import { ErrorMessage, Loading } from "./ui";
import { checkVocabulary, type Pictures, VocabularyContext, type VocabularyInfo } from "./vocabulary";
import { CasesPage } from "./pages/CasesPage";
import { CasePage } from "./pages/CasePage";
import { DialoguePage } from "./dialogue/DialoguePage";
import { SearchPage } from "./pages/SearchPage";
import { FaceSearchPage } from "./pages/FaceSearchPage";
import { SketchPage } from "./pages/SketchPage";
import { RecordsPage } from "./pages/RecordsPage";
import { RecordPage } from "./pages/RecordPage";
import { ViewsPage } from "./pages/ViewsPage";
import { AuditPage } from "./pages/AuditPage";
import { AccountsPage } from "./pages/AccountsPage";
import { LivenessPage } from "./pages/LivenessPage";

type Boot = { state: "loading" } | { state: "signed-out"; reason?: string } | { state: "signed-in"; user: UserOut };

export function App() {
  const [boot, setBoot] = useState<Boot>({ state: "loading" });

  useEffect(() => {
    call(currentSession()).then(
      (s) => setBoot({ state: "signed-in", user: s.user }),
      () => setBoot({ state: "signed-out" }),
    );
    const expired = () =>
      setBoot((b) => (b.state === "signed-in" ? { state: "signed-out", reason: "Your session has ended. Please sign in again." } : b));
    window.addEventListener("session-expired", expired);
    return () => window.removeEventListener("session-expired", expired);
  }, []);

  if (boot.state === "loading") return <Loading what="the console" />;
  if (boot.state === "signed-out") return <LoginPage reason={boot.reason} onSignedIn={(user) => setBoot({ state: "signed-in", user })} />;
  return <SignedIn user={boot.user} onSignedOut={() => setBoot({ state: "signed-out" })} />;
}

function LoginPage({ onSignedIn, reason }: { onSignedIn: (user: UserOut) => void; reason?: string }) {
  const [username, setUsername] = useState("");
  const [password, setPassword] = useState("");
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  useEffect(() => {
    document.title = "Sign in · Eyewitness console";
  }, []);
  const submit = async (event: FormEvent) => {
    event.preventDefault();
    setBusy(true);
    setError(null);
    try {
      const session = await call(loginSession({ body: { username, password } }));
      setPassword("");
      onSignedIn(session.user);
    } catch (err) {
      setError(err);
    } finally {
      setBusy(false);
    }
  };
  return (
    <main className="login" id="main">
      <form onSubmit={submit} className="card login-card" aria-labelledby="login-title">
        <h1 id="login-title">Eyewitness console</h1>
        <p className="muted">Statements, possible matches and composite sketches. Sign in with your account.</p>
        {reason && !error ? <p className="notice" role="status">{reason}</p> : null}
        <label>
          Username
          <input name="username" autoComplete="username" value={username} onChange={(e) => setUsername(e.target.value)} required autoFocus />
        </label>
        <label>
          Password
          <input name="password" type="password" autoComplete="current-password" value={password} onChange={(e) => setPassword(e.target.value)} required />
        </label>
        <ErrorMessage error={error} title="Could not sign in" />
        <button type="submit" className="primary" disabled={busy}>
          {busy ? "Signing in…" : "Sign in"}
        </button>
      </form>
    </main>
  );
}

function SignedIn({ user, onSignedOut }: { user: UserOut; onSignedOut: () => void }) {
  const [vocabulary, setVocabulary] = useState<VocabularyInfo | null>(null);
  const [error, setError] = useState<unknown>(null);

  useEffect(() => {
    let live = true;
    (async () => {
      const vocab = checkVocabulary(await call(getVocabulary()));
      // Prototype pictures are optional: without them the numbered choices show their labels only.
      const pictures: Pictures = {};
      try {
        for (const p of await call(listPrototypes())) (pictures[p.attribute] ??= {})[String(p.code)] = p.url;
      } catch (err) {
        if (!isMissingEndpoint(err)) console.warn("prototype pictures unavailable", err);
      }
      if (live) setVocabulary({ vocabulary: vocab, pictures });
    })().catch((err) => live && setError(err));
    return () => {
      live = false;
    };
  }, []);

  const signOut = useCallback(async () => {
    try {
      await call(logout());
    } catch {
      // Signing out of an expired session is fine.
    }
    navigate("/", { replace: true });
    onSignedOut();
  }, [onSignedOut]);

  const session: SessionInfo = {
    user,
    can: (role: Role) => roleAtLeast(user.role, role),
    signOut,
  };

  return (
    <SessionContext.Provider value={session}>
      <a className="skip" href="#main">
        Skip to content
      </a>
      <Header />
      <main id="main" tabIndex={-1}>
        <ErrorMessage error={error} title="The console could not start" />
        {vocabulary ? (
          <VocabularyContext.Provider value={vocabulary}>
            <Routes />
          </VocabularyContext.Provider>
        ) : error ? null : (
          <Loading what="the vocabulary" />
        )}
      </main>
    </SessionContext.Provider>
  );
}

function Header() {
  const { path } = useLocation();
  return (
    <SessionContext.Consumer>
      {(session) =>
        session && (
          <header className="top">
            <Link href="/" className="brand">
              Eyewitness console
            </Link>
            <nav aria-label="Main">
              <ul>
                <NavItem href="/" current={path === "/" || path.startsWith("/cases") || path.startsWith("/sketches")}>
                  Cases
                </NavItem>
                <NavItem href="/records" current={path.startsWith("/records")}>
                  Records
                </NavItem>
                <NavItem href="/liveness" current={path.startsWith("/liveness")}>
                  Liveness check
                </NavItem>
                {session.can("analyst") && (
                  <NavItem href="/views" current={path.startsWith("/views")}>
                    Training views
                  </NavItem>
                )}
                {session.can("admin") && (
                  <NavItem href="/audit" current={path.startsWith("/audit")}>
                    Audit trail
                  </NavItem>
                )}
                {session.can("admin") && (
                  <NavItem href="/accounts" current={path.startsWith("/accounts")}>
                    Accounts
                  </NavItem>
                )}
              </ul>
            </nav>
            <div className="who">
              <span>
                {session.user.full_name || session.user.username} <span className="role">{session.user.role}</span>
              </span>
              <button type="button" onClick={() => void session.signOut()}>
                Sign out
              </button>
            </div>
          </header>
        )
      }
    </SessionContext.Consumer>
  );
}

function NavItem({ href, current, children }: { href: string; current: boolean; children: ReactNode }) {
  return (
    <li>
      <Link href={href} aria-current={current ? "page" : undefined}>
        {children}
      </Link>
    </li>
  );
}

const idParam = (value: string | null): number | undefined => (value && /^[1-9][0-9]{0,9}$/.test(value) ? Number(value) : undefined);

function Routes() {
  const { path, query } = useLocation();
  let params: Record<string, string> | null;
  if (path === "/" || path === "/cases") return <CasesPage />;
  if ((params = match("/cases/:id", path))) return <CasePage caseId={Number(params.id)} />;
  if ((params = match("/cases/:id/statement", path))) return <DialoguePage caseId={Number(params.id)} />;
  if ((params = match("/cases/:id/search", path))) return <SearchPage caseId={Number(params.id)} />;
  if ((params = match("/cases/:id/faces", path))) return <FaceSearchPage caseId={Number(params.id)} />;
  if ((params = match("/sketches/:id", path))) return <SketchPage sketchId={params.id} />;
  if (path === "/records") return <RecordsPage />;
  if ((params = match("/records/:id", path))) return <RecordPage personId={Number(params.id)} />;
  if (path === "/liveness") return <LivenessPage personId={idParam(query.get("person"))} caseId={idParam(query.get("case"))} />;
  if (path === "/views") return <ViewsPage />;
  if (path === "/audit") return <AuditPage />;
  if (path === "/accounts") return <AccountsPage />;
  return (
    <section>
      <h1>Page not found</h1>
      <p>
        There is nothing at <code>{path}</code>. <Link href="/">Back to the cases</Link>.
      </p>
    </section>
  );
}
