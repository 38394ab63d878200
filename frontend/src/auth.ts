/**
 * The bearer token (CONTRACT.md "Tokens"): taken from `/?token=<token>` once and then dropped from
 * the address bar, so it does not stay in history, bookmarks or a screenshot of the window. It is
 * kept for this tab only (sessionStorage), which survives a reload but not closing the tab.
 */

const KEY = "ferry.token";

export class TokenStore {
  constructor(private readonly storage: Storage = sessionStorage) {}

  get(): string | null {
    return this.storage.getItem(KEY);
  }

  set(token: string): void {
    this.storage.setItem(KEY, token);
  }

  clear(): void {
    this.storage.removeItem(KEY);
  }

  /** Move a `token` query parameter from the address into the store. */
  takeFromAddress(): void {
    const url = new URL(location.href);
    const token = url.searchParams.get("token");
    if (token === null) return;
    if (token) this.set(token);
    url.searchParams.delete("token");
    history.replaceState(history.state, "", url);
  }
}

/** Ask the operator for a token; resolves when one is entered. */
export function askForToken(dialog: HTMLDialogElement, reason: string): Promise<string> {
  const form = dialog.querySelector("form")!;
  const input = dialog.querySelector<HTMLInputElement>("input[name=token]")!;
  dialog.querySelector(".login-reason")!.textContent = reason;
  input.value = "";
  if (!dialog.open) dialog.showModal();
  input.focus();
  return new Promise((resolve) => {
    form.addEventListener("submit", function submitted(event) {
      event.preventDefault();
      const token = input.value.trim();
      if (!token) return;
      form.removeEventListener("submit", submitted);
      dialog.close();
      resolve(token);
    });
  });
}
