/**
 * A press-and-hold guard: the action runs only after the button has been held down for `holdMs`
 * (mouse, touch or the keyboard's Space/Enter), so a stray click cannot trigger it. The fill that
 * grows while holding shows how long is left; letting go early cancels.
 */

export function guardWithHold(button: HTMLElement, holdMs: number, action: () => void): void {
  let timer: number | undefined;
  button.style.setProperty("--hold-ms", `${holdMs}ms`);

  const start = () => {
    if (timer !== undefined) return;
    button.classList.add("holding");
    timer = window.setTimeout(() => {
      cancel();
      action();
    }, holdMs);
  };
  const cancel = () => {
    window.clearTimeout(timer);
    timer = undefined;
    button.classList.remove("holding");
  };

  button.addEventListener("pointerdown", (event) => {
    button.setPointerCapture(event.pointerId);
    start();
  });
  for (const type of ["pointerup", "pointercancel", "lostpointercapture"]) button.addEventListener(type, cancel);
  button.addEventListener("keydown", (event) => {
    if ((event.key === " " || event.key === "Enter") && !event.repeat) start();
  });
  button.addEventListener("keyup", cancel);
  button.addEventListener("blur", cancel);
  // A click alone does nothing but say how to use it.
  button.addEventListener("click", (event) => event.preventDefault());
}
