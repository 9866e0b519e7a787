// Who is signed in (from GET /api/auth/me; the session itself is an HttpOnly cookie the page never sees).
import { createContext, useContext } from "react";
import type { UserOut } from "./client/types.gen";

export type Role = UserOut["role"];
const RANK: Record<Role, number> = { officer: 1, analyst: 2, admin: 3 };

export interface SessionInfo {
  user: UserOut;
  /** True when the signed-in role is at least `role` (officer < analyst < admin), as the API checks. */
  can: (role: Role) => boolean;
  signOut: () => Promise<void>;
}

export const SessionContext = createContext<SessionInfo | null>(null);

export function useSession(): SessionInfo {
  const session = useContext(SessionContext);
  if (!session) throw new Error("useSession outside a signed-in page");
  return session;
}

export function roleAtLeast(have: Role, want: Role): boolean {
  return RANK[have] >= RANK[want];
}
