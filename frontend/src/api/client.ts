/**
 * The REST client: openapi-fetch typed by the generated schema.d.ts, so every path, body and
 * response here is checked against the backend's pydantic models at build time.
 */

import createClient from "openapi-fetch";
import type { components, paths } from "./schema";

export type Schemas = components["schemas"];
export type VesselState = Schemas["VesselState"];
export type ApiClient = ReturnType<typeof createClient<paths>>;

/** A refused request, carrying the backend's one-sentence `detail` (CONTRACT.md "Errors"). */
export class ApiError extends Error {
  constructor(readonly status: number, detail: string) {
    super(detail);
  }
}

/** The header naming the console a command comes from (backend/core/config.py CLIENT_HEADER). */
const CLIENT_HEADER = "X-Ferry-Client";

/**
 * A client that sends the current token and this console's id on every request and reports a 401,
 * so the console can ask for a new token instead of failing quietly.
 */
export function createApi(token: () => string | null, onUnauthorized: () => void, clientId: string): ApiClient {
  const client = createClient<paths>({ baseUrl: location.origin });
  client.use({
    onRequest({ request }) {
      const current = token();
      if (current) request.headers.set("Authorization", `Bearer ${current}`);
      request.headers.set(CLIENT_HEADER, clientId);
      return request;
    },
    onResponse({ response }) {
      if (response.status === 401) onUnauthorized();
      return response;
    },
  });
  return client;
}

interface Outcome<T> {
  data?: T;
  error?: unknown;
  response: Response;
}

/** The data of a call, or an ApiError with the backend's explanation. */
export async function unwrap<T>(call: Promise<Outcome<T>>): Promise<T> {
  const { data, error, response } = await call;
  if (response.ok) return data as T;
  throw new ApiError(response.status, detailOf(error) ?? `${response.status} ${response.statusText}`);
}

function detailOf(error: unknown): string | null {
  if (error && typeof error === "object" && "detail" in error) {
    const detail = (error as { detail: unknown }).detail;
    if (typeof detail === "string") return detail;
    // FastAPI's validation errors: a list of {loc, msg}; name the first field that is wrong.
    if (Array.isArray(detail) && detail.length > 0) {
      const first = detail[0] as { loc?: unknown[]; msg?: string };
      return `${(first.loc ?? []).join(".")}: ${first.msg ?? "invalid"}`;
    }
  }
  return null;
}
